#include "emu/dump_description.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include <toml++/toml.h>

#include "emu/address_map.hpp"
#include "emu/layout_names.hpp"
#include "framebuffer/output_set.hpp"
#include "framebuffer/input_file.hpp"
#include "renderer/input_error.hpp"
#include "renderer/toml_file.hpp"

namespace fb76 {

namespace {

// What the address map says the words hold, for a reader of the file (fb76 itself takes the
// ranges from its own map and checks that they agree).
void write_ranges(std::ostream& file, const AddressMap& map) {
  file << "\n# The address map of this layout and phase: byte addresses in octal, last word inclusive.\n";
  for (const AddressRange& r : map.ranges)
    file << "[[ranges]]\nname = \"" << r.name << "\"\nfirst = \"" << octal(r.first) << "\"\nlast = \""
         << octal(r.last) << "\"\norder = \"" << r.order << "\"\n";
}

void check_ranges(const toml::table& t, const AddressMap& map, const std::filesystem::path& path) {
  const toml::array* ranges = t["ranges"].as_array();
  if (!ranges) return;
  const auto line = static_cast<int>(ranges->source().begin.line);
  bool same = ranges->size() == map.ranges.size();
  for (std::size_t k = 0; same && k < ranges->size(); ++k) {
    const toml::table* r = (*ranges)[k].as_table();
    same = r && (*r)["first"].value_or(std::string()) == octal(map.ranges[k].first) &&
           (*r)["last"].value_or(std::string()) == octal(map.ranges[k].last);
  }
  if (!same)
    throw InputError(path, line,
                     std::string("the ranges disagree with fb76's address map of the ") + map.layout + " layout (" +
                         contents_name(map.contents) + "): remove them, or correct layout and contents");
}

// near and far, both or neither: finite, far beyond near, their distance finite (the depth
// codes' step), or the inspector would read words as infinite depths.
std::optional<DepthMapping> depth_range(const toml::table& t, const std::filesystem::path& path) {
  if (!t.contains("near") && !t.contains("far")) return std::nullopt;
  const char* key = t.contains("near") ? "near" : "far";
  const auto near = t["near"].value<double>(), far = t["far"].value<double>();
  if (near && far && std::isfinite(*near) && std::isfinite(*far) && *far > *near && std::isfinite(*far - *near))
    return DepthMapping{*near, *far};
  throw InputError(path, static_cast<int>(t[key].node()->source().begin.line),
                   "near and far must both be given, as finite numbers with far greater than near (the eye "
                   "depths of depth codes 0 and 65534): correct them, or remove both");
}

}  // namespace

std::filesystem::path description_path(const std::filesystem::path& dump) {
  return dump.string() + ".toml";
}

std::string dump_description_text(const DumpDescription& d, const std::filesystem::path& dump,
                                  const std::string& writer) {
  std::ostringstream file;
  file << "# What " << dump.filename().string() << " holds (written by " << writer << ")\n"
       << "layout = \"" << d.layout << "\"\n"
       << "contents = \"" << (d.contents == MemoryContents::planes ? "planes" : "display") << "\"\n"
       << "band = " << d.band << "\n";
  if (d.depth) file << std::setprecision(17) << "near = " << d.depth->near << "\nfar = " << d.depth->far << "\n";
  write_ranges(file, address_map(*layout_named(d.layout), d.contents));
  return file.str();
}

void save_dump_description(const DumpDescription& d, const std::filesystem::path& dump, const std::string& writer) {
  write_output(description_path(dump), "the dump's description", dump_description_text(d, dump, writer));
}

std::optional<DumpDescription> load_dump_description(const std::filesystem::path& dump) {
  const auto path = description_path(dump);
  if (path.native().find('\0') != std::string::npos) check_input_file(path);  // a NUL: refused, not cut short
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !std::filesystem::is_symlink(path, ec)) return std::nullopt;
  const toml::table t = read_toml_file(path);
  const auto line_of = [&t](const char* key) { return static_cast<int>(t[key].node()->source().begin.line); };
  DumpDescription d;
  if (t.contains("layout")) {
    d.layout = t["layout"].value_or(std::string());
    if (!layout_named(d.layout))
      throw InputError(path, line_of("layout"), std::string("unknown layout: expected one of ") + kLayoutNames);
  }
  if (t.contains("contents")) {
    const std::string c = t["contents"].value_or(std::string());
    if (c != "planes" && c != "display")
      throw InputError(path, line_of("contents"), "contents must be \"planes\" or \"display\"");
    d.contents = c == "planes" ? MemoryContents::planes : MemoryContents::display;
  }
  if (t.contains("band")) {
    const auto band = t["band"].value<int>();
    if (!band || *band < 0) throw InputError(path, line_of("band"), "band must be a whole number from 0");
    d.band = *band;
  }
  const BandLayout layout = *layout_named(d.layout);
  if (d.band >= layout.band_count())
    throw InputError(path, line_of(t.contains("band") ? "band" : "layout"),
                     "band " + std::to_string(d.band) + " does not exist: the " + d.layout + " layout has bands 0 to " +
                         std::to_string(layout.band_count() - 1));
  check_ranges(t, address_map(*layout_named(d.layout), d.contents), path);
  d.depth = depth_range(t, path);
  return d;
}

}  // namespace fb76
