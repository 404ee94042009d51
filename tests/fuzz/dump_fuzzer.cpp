// libFuzzer target: a memory dump with its description (framebuffer/memory_image.hpp,
// emu/dump_description.hpp), and what `fb76 view` and the console make of them: every view's
// picture and the pixel inspector's reading of words. The input's parts are the description
// (memory.fb.toml) and the dump's bytes: written as they are (memory.fb, nearly always of the
// wrong size) and repeated to the memory's size (tiled.fb, so that the views get words).
#include <cstddef>
#include <cstdint>
#include <string>

#include "emu/dump_description.hpp"
#include "emu/layout_names.hpp"
#include "emu/viewer/pixel_inspector.hpp"
#include "emu/viewer/view_mapping.hpp"
#include "framebuffer/memory_image.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"
#include "tests/fuzz/fuzz_files.hpp"

namespace {

// What the viewer shows of the memory, and the inspector's reading of a few of its pixels.
void look_at(const fb76::Memory& memory, const fb76::DumpDescription& d, std::string_view words) {
  const fb76::BandLayout layout = *fb76::layout_named(d.layout);
  for (const fb76::View view : {fb76::View::display, fb76::View::intensity, fb76::View::depth, fb76::View::raw}) {
    fb76::ViewSettings settings;
    settings.false_colour = view == fb76::View::depth && !words.empty() && (words[0] & 1);
    fb76::map_view(memory, layout, view, settings);
    for (std::size_t i = 0; i + 4 <= words.size() && i < 32; i += 4) {
      const auto at = [&](std::size_t k) { return static_cast<unsigned char>(words[i + k]); };
      const int x = (at(0) | (at(1) << 8)) % 1100 - 50, y = (at(2) | (at(3) << 8)) % 1100 - 50;
      if (const auto seen = fb76::inspect(memory, layout, view, d.contents, x, y, d.depth)) seen->lines();
    }
  }
}

}  // namespace

int fb76::fuzz::dump_input(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = fb76::fuzz;
  const auto parts = fuzz::split_parts(data, size, 2);
  fuzz::write_part("memory.fb.toml", parts[0]);
  fuzz::write_part("tiled.fb.toml", parts[0]);
  const auto dump = fuzz::write_part("memory.fb", parts[1]);
  try {
    const fb76::DumpDescription d = fb76::load_dump_description(dump).value_or(fb76::DumpDescription{});
    fb76::Memory memory(fb76::layout_named(d.layout)->memory_words());
    try {
      fb76::load_memory_image(memory, dump);
    } catch (const fb76::FileError&) {
    }
    std::string tiled(memory.size_bytes(), '\0');
    for (std::size_t i = 0; !parts[1].empty() && i < tiled.size(); ++i) tiled[i] = parts[1][i % parts[1].size()];
    const auto tiled_dump = fuzz::write_part("tiled.fb", tiled);
    fb76::load_memory_image(memory, tiled_dump);
    look_at(memory, d, parts[1]);
    fb76::dump_description_text(d, tiled_dump);
  } catch (const fb76::InputError&) {
  } catch (const fb76::FileError&) {
  }
  return 0;
}

FB76_FUZZ_TARGET(dump_input)
