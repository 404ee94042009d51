#include "emu/commands/generate_command.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "emu/commands/city_scene.hpp"
#include "emu/commands/command_exit.hpp"
#include "emu/commands/messages_to_stderr.hpp"
#include "emu/commands/patch_file_text.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/output_set.hpp"
#include "framebuffer/picture_export.hpp"
#include "framebuffer/picture_import.hpp"
#include "renderer/anamorph.hpp"
#include "renderer/texture_sources.hpp"

namespace fb76 {

namespace {

struct GenerateOptions {
  std::string source;
  std::string output;
  std::string from;
  int size = 256;
  std::optional<std::uint32_t> seed;
  std::uint64_t count = 1000;                           // city: objects
  std::string teapot = "fixtures/newell-teapot.txt";    // city: the teapot's patches, copied beside the scene
};

// A name a picture reader would take for a picture (PNG, TIFF, OpenEXR, JPEG).
bool is_picture_name(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".exr" || ext == ".jpg" || ext == ".jpeg";
}

std::string png_of(const Texture& t, const std::string& path) {
  return encode_png8(path, t.width(), t.height(), 1, texture_bytes(t));
}

std::string anamorph_text() {
  const Anamorph a;
  return patch_file_text({a.patch()},
                     "Anamorphic patch for a cylindrical mirror (fb76 generate anamorph; renderer/anamorph.hpp):\n"
                     "radius " + std::to_string(a.radius) + ", eye " + std::to_string(a.eye_distance) + " away at " +
                         std::to_string(a.elevation_degrees) +
                         " degrees elevation; least-squares bicubic fit of the reflected rays.");
}

std::string contents_of(const GenerateOptions& o) {
  if (o.source == "grid") return png_of(grid_pattern(o.size), o.output);
  if (o.source == "sketch") return png_of(sketch_pattern(o.size, o.seed.value_or(1975)), o.output);
  if (o.source == "fourier") return png_of(fourier_pattern(o.size, o.seed.value_or(1976)), o.output);
  if (o.source == "room") return png_of(room_environment(2 * o.size, o.size), o.output);
  if (o.source == "checker") return png_of(checker_pattern(o.size), o.output);
  if (o.source == "zoneplate") return png_of(zone_plate_pattern(o.size), o.output);
  if (o.source == "photo") return png_of(reduce_picture(read_grey_picture(o.from), o.size), o.output);
  return anamorph_text();
}

// A file's bytes, or a FileError naming it.
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot be read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The city: its scene and, beside it, its two patch files named after it.
void run_generate_city(const GenerateOptions& o) {
  if (std::filesystem::path(o.output).extension() != ".toml")
    throw CommandExit(2, "fb76: generate city writes a scene: name it .toml, not " + o.output);
  const std::filesystem::path scene(o.output);
  const std::string stem = scene.stem().string();
  const std::filesystem::path teapot = scene.parent_path() / (stem + "-teapot.txt");
  const std::filesystem::path building = scene.parent_path() / (stem + "-building.txt");
  OutputSet outputs;
  outputs.add_input(o.teapot, "the teapot's patches (--teapot)");
  const std::size_t scene_out = outputs.add_output(scene, "the scene");
  const std::size_t teapot_out = outputs.add_output(teapot, "the teapot's patches");
  const std::size_t building_out = outputs.add_output(building, "the building's patches");
  outputs.set_contents(scene_out, city_scene_text(o.count, teapot.filename().string(), building.filename().string()));
  outputs.set_contents(teapot_out, file_text(o.teapot));
  outputs.set_contents(building_out, patch_file_text(building_patches(), "The building of fb76 generate city: a box "
                                                                          "of four walls and a roof, flat bicubic patches."));
  outputs.commit();
  const MessagesToStderr messages(outputs.writes_standard_output());
  std::cout << "wrote " << o.output << ", " << teapot.string() << " and " << building.string() << " (" << o.count
            << " objects)\n";
}

// The output is checked before the pattern is made, and refused if it is the photograph.
void run_generate(const GenerateOptions& o) {
  if (o.source == "city") return run_generate_city(o);
  if (o.source == "photo" && o.from.empty()) throw CommandExit(2, "fb76: generate photo needs --from PICTURE");
  if (o.source != "anamorph") check_png_name(o.output);
  if (o.source == "anamorph" && is_picture_name(o.output))
    throw CommandExit(2, "fb76: generate anamorph writes a patch file (text), not a picture: name it .txt, not " +
                             o.output);
  OutputSet outputs;
  if (!o.from.empty()) outputs.add_input(o.from, "the photograph (--from)");
  const std::size_t out = outputs.add_output(o.output, o.source == "anamorph" ? "the patch file" : "the pattern");
  outputs.set_contents(out, contents_of(o));
  outputs.commit();
  const MessagesToStderr messages(outputs.writes_standard_output());
  std::cout << "wrote " << o.output << '\n';
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Make a pattern, the room environment or the anamorphic patch of the figures");
  cmd->add_option("source", o->source,
                  "grid (fig. 2), sketch (fig. 3), photo (fig. 4, with --from), anamorph (fig. 5, a patch file), "
                  "fourier (fig. 6); room (the environment of figs. 8 and 10, 2*size x size); checker, zoneplate "
                  "(aliasing measurements); city (a scene tree of --count teapots and buildings, docs/hierarchy.md)")
      ->required()
      ->check(CLI::IsMember({"grid", "sketch", "photo", "anamorph", "fourier", "room", "checker", "zoneplate", "city"}));
  cmd->add_option("-o,--output", o->output, "File to write: .png for patterns, .txt for the patch")->required();
  cmd->add_option("--from", o->from, "photo: the photograph to reduce")->check(CLI::ExistingFile);
  cmd->add_option("--size", o->size, "Pattern size in texels")->check(CLI::Range(8, 4096))->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the sketch's jitter or the Fourier phases");
  cmd->add_option("--count", o->count, "city: how many objects")
      ->check(CLI::Range(std::uint64_t{1}, kCityMaxCount))
      ->capture_default_str();
  cmd->add_option("--teapot", o->teapot, "city: the teapot's patch file, copied beside the scene")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  cmd->callback([o] { run_generate(*o); });
}

}  // namespace fb76
