#include "emu/scene_inputs.hpp"

#include <system_error>

#include <toml++/toml.h>

#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"
#include "renderer/toml_file.hpp"

namespace fb76 {

std::vector<std::filesystem::path> scene_inputs(const std::filesystem::path& scene) {
  toml::table root;
  try {
    root = read_toml_file(scene);
  } catch (const InputError&) {
    return {};
  } catch (const FileError&) {
    return {};
  }
  std::vector<std::filesystem::path> files;
  // A stack rather than recursion, though read_toml_file bounds the nesting.
  std::vector<const toml::node*> pending = {&root};
  while (!pending.empty()) {
    const toml::node* node = pending.back();
    pending.pop_back();
    if (const toml::table* t = node->as_table()) {
      for (const auto& [key, value] : *t) pending.push_back(&value);
    } else if (const toml::array* a = node->as_array()) {
      for (const toml::node& value : *a) pending.push_back(&value);
    } else if (const auto* s = node->as_string()) {
      const std::filesystem::path file = scene.parent_path() / s->get();
      std::error_code ec;
      if (std::filesystem::is_regular_file(file, ec)) files.push_back(file);
    }
  }
  return files;
}

}  // namespace fb76
