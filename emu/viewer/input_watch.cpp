#include "emu/viewer/input_watch.hpp"

#include <system_error>

#include "emu/scene_inputs.hpp"

namespace fb76 {

InputWatch::InputWatch(std::filesystem::path scene) : scene_(std::move(scene)) { take(); }

InputWatch::Seen InputWatch::look(const std::filesystem::path& path) {
  std::error_code error;
  Seen s{path, -1, -1};
  const auto time = std::filesystem::last_write_time(path, error);
  if (error) return s;
  s.modified = std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
  const auto size = std::filesystem::file_size(path, error);
  s.size = error ? -1 : static_cast<std::int64_t>(size);
  return s;
}

// A scene that no longer parses lists no inputs: the last good list is kept beside it, so that
// fixing a texture or the scene is seen either way.
void InputWatch::take() {
  std::vector<std::filesystem::path> paths = scene_inputs(scene_);
  if (paths.empty())
    for (std::size_t k = 1; k < seen_.size(); ++k) paths.push_back(seen_[k].path);
  seen_.clear();
  seen_.push_back(look(scene_));
  for (const auto& p : paths) seen_.push_back(look(p));
}

bool InputWatch::changed() const {
  for (const Seen& s : seen_) {
    const Seen now = look(s.path);
    if (now.modified != s.modified || now.size != s.size) return true;
  }
  return false;
}

}  // namespace fb76
