#include "emu/commands/view_command.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emu/commands/command_exit.hpp"
#include "emu/commands/threads_option.hpp"
#include "emu/console_numbers.hpp"
#include "emu/dump_description.hpp"
#include "emu/layout_names.hpp"
#include "emu/run_control.hpp"
#include "emu/viewer/live_render.hpp"
#include "emu/viewer/orbit_render.hpp"
#include "emu/viewer/orbit_session.hpp"
#include "emu/viewer/viewer_window.hpp"
#include "emu/viewer/viewport.hpp"
#include "framebuffer/memory_image.hpp"
#include "renderer/arithmetic.hpp"
#include "renderer/scene_reader.hpp"

namespace fb76 {

namespace {

struct ViewCommandOptions {
  std::string input;
  std::optional<std::string> layout;
  std::optional<int> band;
  std::optional<std::string> contents;
  std::string view;
  std::string window = "800x560";
  std::optional<std::string> cursor;
  bool paused = false;
  std::optional<std::uint64_t> pause_at_write;
  double speed = 0;
  std::vector<std::string> watch, watch_range, deposit;
  std::optional<double> break_at_time;
  std::optional<int> pace_1976;
  std::optional<std::string> memory;
  std::optional<std::string> arith;  // of a scene's render; none: the scene's own
  std::optional<std::string> subdivision;  // likewise
  std::optional<std::string> zoom, dock, keys, select, reference, compare;
  bool decimal = false, no_labels = false;
  // The orbit (emu/viewer/orbit_session.hpp).
  bool orbit = false;
  std::optional<std::string> orbit_pose, orbit_step;
  OrbitPose start;
  OrbitScript script;
  unsigned threads = host_threads();
  ViewerOptions viewer;
  // Parsed and checked against the address map before anything runs.
  std::vector<ByteAddress> watch_addresses;
  std::vector<WordRange> watch_ranges;
};

View view_named(const std::string& name) {
  if (name == "display") return View::display;
  if (name == "intensity") return View::intensity;
  if (name == "depth") return View::depth;
  return View::raw;
}

std::pair<double, double> parse_pair(const std::string& text, char sep, const char* what) {
  const auto at = text.find(sep);
  try {
    if (at == std::string::npos) throw std::invalid_argument(what);
    return {std::stod(text.substr(0, at)), std::stod(text.substr(at + 1))};
  } catch (const std::exception&) {
    throw CommandExit(2, std::string("fb76: ") + what + ": expected two numbers separated by '" + sep + "', not '" + text + "'");
  }
}

// Pauses, watches, time breaks and paces of a render (its clock is set before this).
void apply_machine_options(const ViewCommandOptions& o, RunControl& control) {
  if (o.paused) control.pause();
  if (o.pause_at_write) control.pause_at_write(*o.pause_at_write);
  if (o.speed > 0) control.set_writes_per_second(o.speed);
  for (const ByteAddress a : o.watch_addresses) control.watch_writes(a);
  for (const WordRange& r : o.watch_ranges) control.watch_changes(r.first, r.last);
  if (o.break_at_time) control.break_at_time(*o.break_at_time);
  if (o.pace_1976) control.set_pace_1976(*o.pace_1976);
}

// The reference picture, read before the window opens (its errors end the command).
std::optional<ReferencePicture> reference_of(const ViewCommandOptions& o, const BandLayout& layout) {
  if (!o.reference) return std::nullopt;
  try {
    return load_reference(*o.reference, layout);
  } catch (const std::exception& e) {
    throw CommandExit(1, std::string("fb76: --reference: ") + e.what());
  }
}

RenderOverrides overrides_of(const ViewCommandOptions& o) {
  RenderOverrides r;
  if (o.arith) r.arith = *arithmetic_named(*o.arith);
  if (o.subdivision) r.subdivision = *subdivision_end_named(*o.subdivision);
  return r;
}

// A render on a worker thread, shown live, reloaded when its files change.
int view_scene(ViewCommandOptions& o) {
  const BandLayout layout = *layout_named(o.layout.value_or("utah"));
  Memory memory(layout.memory_words());
  RunControl control;
  LiveRender live(o.input, layout, memory, control, overrides_of(o));
  const std::optional<ReferencePicture> reference = reference_of(o, layout);
  apply_machine_options(o, control);

  MemoryInfo info;
  info.layout = layout;
  info.live = true;
  info.depth = live.depth();
  info.reference = reference ? &*reference : nullptr;
  live.start();
  const int status = run_viewer(memory, info, &control, &live, o.viewer);
  live.stop();  // closing the window mid-render ends the job at its next write
  const RunControl::Snapshot end = control.snapshot();
  if (end.state == RunState::failed) {
    std::cerr << "fb76: the render failed: " << end.error << '\n';
    return 1;
  }
  return status;
}

// The orbit: each new camera rendered through the memory on the render thread, the window
// showing the last finished picture (a memory of its own, into which each is taken).
int view_orbit(ViewCommandOptions& o) {
  const BandLayout layout = *layout_named(o.layout.value_or("utah"));
  Scene scene = read_scene(o.input);
  for (const std::string& w : scene.warnings) std::cerr << "fb76: " << w << '\n';
  overrides_of(o).apply(scene);
  Memory machine(layout.memory_words()), shown(layout.memory_words());
  RunControl control;
  OrbitRender render(std::move(scene), layout, machine, control, o.threads);
  OrbitSession session(render, shown, o.start, o.script, std::cout);
  MemoryInfo info;
  info.layout = layout;
  info.contents = MemoryContents::display;
  if (!o.viewer.view_chosen) o.viewer.view = View::display;
  render.start();
  const int status = run_viewer(shown, info, nullptr, nullptr, o.viewer, &session);
  render.stop();  // closing the window mid-picture ends the job at its next write
  return status;
}

// A saved memory image, described by the file beside it or by the command line.
int view_dump(ViewCommandOptions& o) {
  DumpDescription d = load_dump_description(o.input).value_or(DumpDescription{});
  if (o.layout) d.layout = *o.layout;
  if (o.contents) d.contents = *o.contents == "planes" ? MemoryContents::planes : MemoryContents::display;
  if (o.band) d.band = *o.band;
  const BandLayout layout = *layout_named(d.layout);
  Memory memory(layout.memory_words());
  load_memory_image(memory, o.input);
  const std::optional<ReferencePicture> reference = reference_of(o, layout);
  MemoryInfo info;
  info.reference = reference ? &*reference : nullptr;
  info.layout = layout;
  info.contents = d.contents;
  info.band = d.band;
  info.depth = d.depth;
  if (!o.viewer.view_chosen) o.viewer.view = d.contents == MemoryContents::display ? View::display : View::intensity;
  return run_viewer(memory, info, nullptr, nullptr, o.viewer);
}

bool is_scene(const ViewCommandOptions& o) { return std::filesystem::path(o.input).extension() == ".toml"; }

// The layout the memory will have: the command line's, else a dump's own description's.
BandLayout layout_of(const ViewCommandOptions& o) {
  if (o.layout || is_scene(o)) return *layout_named(o.layout.value_or("utah"));
  return *layout_named(load_dump_description(o.input).value_or(DumpDescription{}).layout);
}

// ADDRESS=WORD.
ViewerOptions::Deposit parse_deposit(const std::string& text, const AddressMap& map) {
  const auto equals = text.find('=');
  if (equals == std::string::npos) throw std::invalid_argument("expected ADDRESS=WORD");
  return {parse_word_address(std::string_view(text).substr(0, equals), map),
          parse_word(std::string_view(text).substr(equals + 1))};
}

// Addresses as DEC wrote them, checked against the address map; a bad one ends the command
// with the machine's own trap message.
void parse_addresses(ViewCommandOptions& o) {
  const AddressMap& map = address_map(layout_of(o), MemoryContents::planes);
  const auto parse = [](const std::string& option, const std::string& text, const auto& how) {
    try {
      return how(text);
    } catch (const std::exception& e) {
      throw CommandExit(2, "fb76: " + option + " " + text + ": " + e.what());
    }
  };
  for (const std::string& a : o.watch)
    o.watch_addresses.push_back(parse("--watch", a, [&map](const std::string& t) { return parse_word_address(t, map); }));
  for (const std::string& r : o.watch_range)
    o.watch_ranges.push_back(parse("--watch-range", r, [&map](const std::string& t) { return parse_word_range(t, map); }));
  if (o.memory)
    o.viewer.memory_at = parse("--memory", *o.memory, [&map](const std::string& t) { return parse_word_address(t, map); });
  for (const std::string& d : o.deposit)
    o.viewer.deposits.push_back(parse("--deposit", d, [&map](const std::string& t) { return parse_deposit(t, map); }));
  const bool machine = !o.watch.empty() || !o.watch_range.empty() || o.break_at_time || o.pace_1976;
  if (machine && !is_scene(o))
    throw CommandExit(2, "fb76: --watch, --watch-range, --break-at-time and --pace-1976 need a render: give a scene (.toml), not a memory image");
}

// --orbit-step AZIMUTH[,ELEVATION].
void parse_orbit_step(ViewCommandOptions& o) {
  if (!o.orbit_step) return;
  const std::optional<OrbitPose> step = parse_orbit_pose(*o.orbit_step + (o.orbit_step->find(',') == std::string::npos ? ",0" : ""));
  if (!step || step->distance != 1)
    throw CommandExit(2, "fb76: --orbit-step " + *o.orbit_step +
                             ": expected AZIMUTH[,ELEVATION]: the degrees added after each picture, e.g. 15 or 15,2");
  o.script.step_azimuth = step->azimuth_degrees;
  o.script.step_elevation = step->elevation_degrees;
}

// The orbit renders picture after picture as the camera moves: the machine's stops and paces,
// the memory image's options and the comparison with one picture do not apply to it.
void check_orbit(ViewCommandOptions& o) {
  if (!o.orbit) return;
  if (!is_scene(o)) throw CommandExit(2, "fb76: --orbit needs a scene (.toml) to render, not a memory image");
  if (o.orbit_pose) {
    const std::optional<OrbitPose> pose = parse_orbit_pose(*o.orbit_pose);
    if (!pose) throw CommandExit(2, "fb76: --orbit-pose " + *o.orbit_pose + ": " + kOrbitPoseExpected);
    o.start = *pose;
  }
  parse_orbit_step(o);
  const std::pair<bool, const char*> refused[] = {
      {o.paused, "--paused"}, {o.pause_at_write.has_value(), "--pause-at-write"}, {o.speed > 0, "--speed"},
      {!o.watch.empty(), "--watch"}, {!o.watch_range.empty(), "--watch-range"},
      {o.break_at_time.has_value(), "--break-at-time"}, {o.pace_1976.has_value(), "--pace-1976"},
      {!o.deposit.empty(), "--deposit"}, {o.viewer.after_reloads > 0, "--after-reloads"},
      {o.reference.has_value(), "--reference"}, {o.viewer.when == ScreenshotWhen::when_paused, "--when-paused"}};
  for (const auto& [given, name] : refused)
    if (given)
      throw CommandExit(2, std::string("fb76: ") + name + " does not apply to --orbit, which renders picture after "
                                                           "picture as the camera moves");
  if (!o.viewer.screenshot.empty() && o.viewer.when != ScreenshotWhen::after_frames && o.script.steps == 0)
    throw CommandExit(2, "fb76: --screenshot with --orbit is taken when a scripted orbit is done: add --orbit-steps N, "
                         "or use --after-frames N");
}

// Options that cannot be met together: the window would wait for ever, or nothing would use them.
void reject_contradictions(const ViewCommandOptions& o) {
  const bool pauses = o.paused || o.pause_at_write || !o.watch.empty() || !o.watch_range.empty() || o.break_at_time;
  const char* pausing = "--paused, --pause-at-write, --watch, --watch-range or --break-at-time";
  const ScreenshotWhen when = !o.viewer.screenshot.empty() && o.viewer.when == ScreenshotWhen::never
                                  ? ScreenshotWhen::when_done : o.viewer.when;
  if (when == ScreenshotWhen::when_paused && !is_scene(o))
    throw CommandExit(2, "fb76: --when-paused: a memory image never pauses; take the screenshot with --after-frames N");
  if (when == ScreenshotWhen::when_paused && !pauses && !o.keys)  // --keys may pause it (Space, N, S)
    throw CommandExit(2, std::string("fb76: --when-paused: nothing would pause the render; add one of ") + pausing +
                             ", or use --when-done");
  if (when == ScreenshotWhen::when_done && pauses && is_scene(o))
    throw CommandExit(2, std::string("fb76: --screenshot waits for the render to finish (--when-done, the default), but ") +
                             pausing + " holds it there first: use --when-paused, or --after-frames N");
  if (o.viewer.after_reloads > 0 && !is_scene(o))
    throw CommandExit(2, "fb76: --after-reloads needs a scene (.toml) to reload, not a memory image");
  if (o.arith && !is_scene(o))
    throw CommandExit(2, "fb76: --arith chooses a render's arithmetic: give a scene (.toml), not a memory image");
  if (o.subdivision && !is_scene(o))
    throw CommandExit(2, "fb76: --subdivision chooses how a render subdivides: give a scene (.toml), not a memory image");
  if (is_scene(o) && (o.band || o.contents))
    throw CommandExit(2, "fb76: --band and --contents describe a memory image; a scene's render says where it is");
  if (o.compare && !o.reference) throw CommandExit(2, "fb76: --compare needs a --reference picture");
}

std::vector<int> parse_keys(const std::string& text) {
  std::vector<int> keys;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string name = text.substr(from, comma - from);
    const std::optional<int> key = key_named(name);
    if (!key)
      throw CommandExit(2, "fb76: --keys: unknown key '" + name +
                               "': expected a letter, a digit, plus, minus, esc, tab, space, f1, f5, left, right, up, "
                               "down, pageup, pagedown, [ or ], separated by commas");
    keys.push_back(*key);
    from = comma + 1;
  }
  return keys;
}

PixelRect parse_rect(const std::string& text) {
  int x0, y0, x1, y1;
  char tail;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &x0, &y0, &x1, &y1, &tail) != 4)
    throw CommandExit(2, "fb76: --select: expected X0,Y0,X1,Y1 (picture pixels, corners included), not '" + text + "'");
  return {x0, y0, x1, y1};
}

void window_options(ViewCommandOptions& o) {
  ViewerOptions& v = o.viewer;
  if (o.zoom) {
    const std::optional<double> z = parse_zoom(*o.zoom);
    if (!z) throw CommandExit(2, "fb76: --zoom " + *o.zoom + ": expected 1/4, 1/2 or a whole number from 1 to 32");
    v.zoom = *z;
  }
  if (o.dock) v.panel_left = *o.dock == "left";
  if (o.keys) v.keys = parse_keys(*o.keys);
  if (o.select) v.select = parse_rect(*o.select);
  if (o.compare) v.compare = *o.compare == "reference" ? Compare::reference : *o.compare == "difference" ? Compare::difference : Compare::memory;
  if (o.decimal) v.base = NumberBase::decimal;
  if (o.no_labels) v.labels = false;
}

void run_view(ViewCommandOptions& o) {
  check_orbit(o);
  if (!o.orbit) reject_contradictions(o);
  if (const BandLayout layout = layout_of(o); o.band && *o.band >= layout.band_count())
    throw CommandExit(2, "fb76: --band " + std::to_string(*o.band) + ": the layout has bands 0 to " +
                             std::to_string(layout.band_count() - 1));
  parse_addresses(o);
  window_options(o);
  if (!display_available()) throw CommandExit(2, "fb76: no display: set DISPLAY, or use fb76 render");
  ViewerOptions& v = o.viewer;
  if (!o.view.empty()) v.view = view_named(o.view), v.view_chosen = true;
  const auto [w, h] = parse_pair(o.window, 'x', "--window");
  v.window_width = static_cast<int>(w), v.window_height = static_cast<int>(h);
  if (v.window_width < 64 || v.window_height < 64) throw CommandExit(2, "fb76: --window must be at least 64x64");
  if (o.cursor) v.cursor = parse_pair(*o.cursor, ',', "--cursor");
  if (!v.screenshot.empty() && v.when == ScreenshotWhen::never) v.when = ScreenshotWhen::when_done;
  v.title = "fb76: " + o.input;
  if (o.orbit) v.title += " (orbit)";
  const int status = o.orbit ? view_orbit(o) : is_scene(o) ? view_scene(o) : view_dump(o);
  if (status != 0) throw CommandExit(status, "");
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Show the frame buffer live while a scene renders, or a saved memory image");
  cmd->add_option("input", o->input, "A scene (.toml) to render live, or a memory image from fb76 render --dump")
      ->required()->check(CLI::ExistingFile);
  cmd->add_option("--layout", o->layout, std::string("Band layout: ") + kLayoutNames + " (a memory image: as recorded beside it)")
      ->check(CLI::IsMember({"utah", "single-band"}));
  cmd->add_option("--arith", o->arith,
                  std::string("A scene's arithmetic of the subdivision and shading (default: the scene's, else double): ") +
                      kArithmeticNames)
      ->check(CLI::IsMember(arithmetic_names()));
  cmd->add_option("--subdivision", o->subdivision,
                  std::string("Where a scene's subdivision stops (default: the scene's, else pixel): ") +
                      kSubdivisionEndNames + "; scan is 1.7 to 5.7 times as fast (docs/benchmarks.md)")
      ->check(CLI::IsMember(subdivision_end_names()));
  cmd->add_option("--band", o->band, "A memory image of a band's planes: which band")->check(CLI::NonNegativeNumber);
  cmd->add_option("--contents", o->contents, "A memory image: 'planes' of a band or the 'display' picture")
      ->check(CLI::IsMember({"planes", "display"}));
  cmd->add_option("--view", o->view, "First view: display, intensity, depth or raw")
      ->check(CLI::IsMember({"display", "intensity", "depth", "raw"}));
  cmd->add_option("--zoom", o->zoom, "Zoom: 1/4, 1/2 or a whole number from 1 to 32 (default: the largest that fits)");
  cmd->add_option("--content-scale", o->viewer.content_scale,
                  "Scale the window, its font and panel by S (default: the monitor's content scale)")
      ->check(CLI::Range(1.0, 4.0));
  cmd->add_option("--dock", o->dock, "Dock the panel at the left or the right of the window (D switches)")
      ->check(CLI::IsMember({"left", "right"}));
  cmd->add_flag("--decimal", o->decimal, "Value labels and statistics in decimal (O switches; default octal)");
  cmd->add_flag("--no-labels", o->no_labels, "No value labels at zoom 16 and more (V shows them)");
  cmd->add_option("--reference", o->reference, "Compare with this picture (PNG, TIFF or EXR, the picture's size)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--compare", o->compare, "With --reference, show at first: memory, reference or difference (C switches)")
      ->check(CLI::IsMember({"memory", "reference", "difference"}));
  cmd->add_option("--select", o->select, "A rectangle X0,Y0,X1,Y1 of picture pixels for the statistics, as if dragged");
  cmd->add_option("--keys", o->keys, "Keys pressed one a frame once the window is open, e.g. plus,plus,h,esc");
  cmd->add_flag("--print-frames", o->viewer.print_frames, "Print a line for every frame drawn (an idle window draws none)");
  cmd->add_option("--window", o->window, "Window size in screen coordinates, WxH")->capture_default_str();
  cmd->add_flag("!--no-panel", o->viewer.panel, "Hide the panel (Tab shows it)");
  cmd->add_flag("!--no-markers", o->viewer.markers, "Hide the band and last-write markers (M shows them)");
  cmd->add_flag("--show-help", o->viewer.help, "Open with the list of keys shown (H hides it)");
  cmd->add_flag("--false-colour", o->viewer.settings.false_colour, "Depth plane in false colour");
  cmd->add_flag("--paused", o->paused, "Start the render paused (Space resumes)");
  cmd->add_option("--pause-at-write", o->pause_at_write, "Pause the render before word write N + 1");
  cmd->add_option("--speed", o->speed, "Word writes per second (default: as fast as the host can)")->check(CLI::NonNegativeNumber);
  auto* speed = cmd->get_option("--speed");
  cmd->add_option("--watch", o->watch, "Pause before any write to the word at ADDRESS (octal; 0x hex, 0d decimal); repeatable");
  cmd->add_option("--watch-range", o->watch_range, "Pause before a write that changes a word in FIRST-LAST; repeatable");
  cmd->add_option("--break-at-time", o->break_at_time, "Pause once the emulated 1976 time reaches SECONDS")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pace-1976", o->pace_1976, "Replay at the 1976 pace, N times faster: 1, 10, 100 or 1000")
      ->check(CLI::IsMember({1, 10, 100, 1000}))->excludes(speed);
  cmd->add_option("--memory", o->memory, "Open the memory window around ADDRESS");
  cmd->add_flag("--follow-inspector", o->viewer.follow_inspector, "Open the memory window following the inspector's pixel");
  cmd->add_flag("--print-stop", o->viewer.print_stop, "Print why the render stopped, at each halt");
  cmd->add_option("--deposit", o->deposit,
                  "ADDRESS=WORD: deposit from the memory window as soon as the render holds still (or at once for a memory image); repeatable");
  cmd->add_option("--screenshot", o->viewer.screenshot, "Take a screenshot of the window (PNG), then close");
  auto* after = cmd->add_option("--after-frames", o->viewer.after_frames, "... after N frames")->check(CLI::PositiveNumber);
  auto* done = cmd->add_flag_callback("--when-done", [o] { o->viewer.when = ScreenshotWhen::when_done; },
                                      "... when the render has finished (the default)");
  auto* paused = cmd->add_flag_callback("--when-paused", [o] { o->viewer.when = ScreenshotWhen::when_paused; },
                                        "... as soon as the render is paused");
  after->excludes(done)->excludes(paused)->needs("--screenshot");
  done->excludes(paused)->needs("--screenshot");
  paused->needs("--screenshot");
  cmd->add_option("--dump", o->viewer.dump, "With --screenshot: also save the memory image at that moment")
      ->needs("--screenshot");
  cmd->add_option("--cursor", o->cursor, "Put the cursor at X,Y (screen coordinates of the window)");
  cmd->add_flag("--print-inspection", o->viewer.print_inspection,
                "With --screenshot: print the inspector's reading at that moment")
      ->needs("--screenshot");
  cmd->add_flag("--print-statistics", o->viewer.print_statistics, "With --screenshot: print the statistics at that moment")
      ->needs("--screenshot");
  cmd->add_option("--after-reloads", o->viewer.after_reloads, "With --screenshot: wait for N reloads of the scene first")
      ->check(CLI::PositiveNumber)->needs("--screenshot");
  auto* orbit = cmd->add_flag("--orbit", o->orbit,
                               "Orbit the scene's camera: left-drag turns it about the look-at point, the wheel dollies; "
                               "each new camera is rendered through the memory and shown");
  cmd->add_option("--orbit-pose", o->orbit_pose,
                  "With --orbit: start at AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, a multiple of the scene's "
                  "distance), as fb76 render --orbit-pose")
      ->needs(orbit);
  auto* steps = cmd->add_option("--orbit-steps", o->script.steps,
                                "With --orbit: a scripted orbit of N pictures, a step after each, then print the rate "
                                "and close")
                    ->check(CLI::Range(1, 1000000))
                    ->needs(orbit);
  cmd->add_option("--orbit-step", o->orbit_step,
                  "With --orbit-steps: AZIMUTH[,ELEVATION], the degrees added after each picture (default 10)")
      ->needs(steps);
  cmd->add_option("--orbit-out", o->script.out,
                  "With --orbit-steps: write each picture into this folder as orbit-NNNN.png")
      ->check(CLI::ExistingDirectory)
      ->needs(steps);
  cmd->add_option("--threads", o->threads,
                  "With --orbit: host threads that subdivide the patches and shade (the same pictures for any "
                  "number; default: the host's cores)")
      ->check(CLI::Range(1u, 256u))
      ->needs(orbit);
  cmd->callback([o, after] {
    if (after->count() > 0) o->viewer.when = ScreenshotWhen::after_frames;
    run_view(*o);
  });
}

}  // namespace fb76
