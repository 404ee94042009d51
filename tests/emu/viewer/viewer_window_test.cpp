// The viewer in a real window (ctest runs this binary under xvfb-run, Mesa llvmpipe): the
// window's own pixels, read back by the viewer's screenshot, against the memory.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <memory>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "emu/address_map.hpp"
#include "emu/band_scheduler.hpp"
#include "emu/clock.hpp"
#include "emu/stop_description.hpp"
#include "emu/viewer/memory_window.hpp"
#include "emu/viewer/value_label.hpp"
#include "emu/viewer/view_mapping.hpp"
#include "emu/viewer/view_values.hpp"
#include "emu/viewer/viewport.hpp"
#include "framebuffer/memory_image.hpp"
#include "framebuffer/picture_export.hpp"
#include "framebuffer/word.hpp"
#include "renderer/scene_reader.hpp"
#include "emu/dump_description.hpp"
#include "support/display.hpp"
#include "support/picture_file.hpp"
#include "support/program.hpp"
#include "support/scenes.hpp"
#include "support/started_program.hpp"
#include "support/temp_dir.hpp"
#include "support/write_recorder.hpp"

namespace fb76 {
namespace {

struct Screenshot {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

Screenshot read_png(const std::filesystem::path& path) {
  Screenshot s;
  try {
    const test::PictureFile file = test::read_picture_file(path);
    if (file.layout.channels != 3) ADD_FAILURE() << path << ": expected 3 channels, not " << file.layout.channels;
    s.width = file.layout.width;
    s.height = file.layout.height;
    s.rgb = file.integers<std::uint8_t>();
  } catch (const ImageLibraryError& e) {
    ADD_FAILURE() << "cannot read " << path << ": " << e.what();
  }
  return s;
}

class ViewerWindow : public ::testing::Test {
 protected:
  void SetUp() override { test::require_display(); }

  static std::string scene() { return test::fixture("scenes/teapot.toml").string(); }

  // Every pixel of the picture's rectangle in the screenshot equals the view's mapping of the
  // memory; every pixel outside it is one background colour. Returns the number of mismatches.
  static int compare(const Screenshot& shot, const Memory& memory, View view, const ViewSettings& settings,
                     int panel_width = 0) {
    const ViewImage image = map_view(memory, BandLayout::utah(), view, settings);
    const WindowMetrics w{shot.width, shot.height, shot.width, shot.height, panel_width};
    const Placement p = place_image(w, image.width, image.height, 1, 0, 0);
    int mismatches = 0;
    const auto background = shot.at(0, 0);
    for (int y = 0; y < shot.height; ++y)
      for (int x = 0; x < shot.width - panel_width; ++x) {
        const int ix = x - p.x0, iy = y - p.y0;
        std::array<std::uint8_t, 3> expected = background;
        if (ix >= 0 && iy >= 0 && ix < image.width && iy < image.height) {
          const std::size_t k = 4 * (static_cast<std::size_t>(iy) * image.width + ix);
          expected = {image.rgba[k], image.rgba[k + 1], image.rgba[k + 2]};
        }
        if (shot.at(x, y) != expected && ++mismatches <= 5)
          ADD_FAILURE() << view_name(view) << ": window pixel (" << x << ", " << y << ")";
      }
    return mismatches;
  }

  test::TempDir dir;
};

TEST_F(ViewerWindow, ShowsEachViewOfTheFinishedRenderExactlyAtOneToOne) {
  const std::pair<View, const char*> views[] = {
      {View::display, "display"}, {View::intensity, "intensity"}, {View::depth, "depth"}, {View::raw, "raw"}};
  for (const auto& [view, name] : views) {
    const auto shot = dir / (std::string(name) + ".png");
    const auto dump = dir / (std::string(name) + ".fb");
    const test::ProgramRun r = test::run_fb76("view " + scene() + " --view " + name +
                                              " --no-panel --no-markers --zoom 1 --window 600x600 --screenshot " +
                                              shot.string() + " --when-done --dump " + dump.string());
    ASSERT_EQ(r.status, 0) << r.output;
    Memory memory;
    load_memory_image(memory, dump);
    EXPECT_EQ(compare(read_png(shot), memory, view, ViewSettings{}), 0) << name;
  }
}

TEST_F(ViewerWindow, PanelLeavesThePictureExact) {
  const auto shot = dir / "panel.png", dump = dir / "panel.fb";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view depth --false-colour --zoom 1 --window 800x560 --screenshot " +
                                            shot.string() + " --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Memory memory;
  load_memory_image(memory, dump);
  ViewSettings settings;
  settings.false_colour = true;
  const Screenshot s = read_png(shot);
  ASSERT_EQ(s.width, 800);
  EXPECT_EQ(compare(s, memory, View::depth, settings, 270), 0);
}

// Paused part-way, the window shows the memory as it is at that moment: a partial band.
TEST_F(ViewerWindow, LiveScreenshotEqualsTheMemoryAtThatMoment) {
  const auto shot = dir / "live.png", dump = dir / "live.fb";
  const std::uint64_t kWrites = 280000;  // band 1 (the teapot's top half) about half drawn
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view intensity --no-panel --no-markers --zoom 1 "
                                            "--window 600x600 --pause-at-write " + std::to_string(kWrites) +
                                            " --screenshot " + shot.string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Memory paused;
  load_memory_image(paused, dump);
  EXPECT_EQ(compare(read_png(shot), paused, View::intensity, ViewSettings{}), 0);

  // The same band, finished, differs from it: the picture was caught part-way.
  const BandLayout layout = BandLayout::utah();
  const int band = 1;
  ASSERT_GT(kWrites, 2u * 2 * 65536);  // after the clearing of band 1
  Memory memory;
  const JobResult job = run_job(read_scene(scene()), layout, memory);
  const AddressRange& intensity = address_map(layout, MemoryContents::planes).range(Region::intensity_plane);
  int drawn = 0, differing = 0;
  for (int line = 0; line < layout.band_lines(); ++line)
    for (int x = 0; x < layout.width(); ++x) {
      const std::uint16_t now = paused.peek(pixel_address(intensity, layout.width(), x, line) / 2);
      const std::uint16_t final_word = job.film.intensity[job.film.index(x, layout.band_first_line(band) + line)];
      drawn += now != 0;
      differing += now != final_word;
    }
  EXPECT_GT(drawn, 100);
  EXPECT_GT(differing, 100);
}

TEST_F(ViewerWindow, InspectorReadsTheMemoryUnderTheCursor) {
  const auto shot = dir / "inspect.png", dump = dir / "inspect.fb";
  // Window 600x600, no panel: the 512x128 depth plane starts at (44, 236).
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view depth --no-panel --zoom 1 --window 600x600 "
                                            "--pause-at-write 300000 --cursor 300.5,320.5 --print-inspection --screenshot " +
                                            shot.string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const WindowMetrics w{600, 600, 600, 600, 0};
  const Placement p = place_image(w, 512, 128, 1, 0, 0);
  const int x = 300 - p.x0, y = 320 - p.y0;
  Memory memory;
  load_memory_image(memory, dump);
  const ByteAddress address =
      pixel_address(address_map(BandLayout::utah(), MemoryContents::planes).range(Region::depth_plane), 512, x, y);
  const std::uint16_t word = memory.peek(address / 2);
  std::ostringstream expect;
  expect << "inspect: pixel (" << x << ", " << y << ")\ninspect: address " << octal(address) << "\ninspect: word "
         << octal(word) << " = 0x";
  EXPECT_NE(r.output.find(expect.str()), std::string::npos) << r.output << "\nexpected: " << expect.str();
  EXPECT_NE(word, 0xFFFF) << "the cursor should be over the teapot";
}

TEST_F(ViewerWindow, ShowsASavedMemoryImage) {
  const auto picture = dir / "t.png", dump = dir / "t.fb", shot = dir / "dump.png";
  ASSERT_EQ(test::run_fb76("render " + scene() + " -o " + picture.string() + " --dump " + dump.string()).status, 0);
  const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --no-panel --zoom 1 --window 600x600 --screenshot " +
                                            shot.string() + " --after-frames 2");
  ASSERT_EQ(r.status, 0) << r.output;
  Memory memory;
  load_memory_image(memory, dump);
  EXPECT_EQ(compare(read_png(shot), memory, View::display, ViewSettings{}), 0);
}

// The window closes after a few frames while a slowly paced render is still running: the
// program must end cleanly (the render thread stops at its next write and is joined).
TEST_F(ViewerWindow, ClosingMidRenderStopsTheRenderCleanly) {
  const auto shot = dir / "early.png";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --speed 2000 --screenshot " + shot.string() +
                                            " --after-frames 5");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(shot));
}

// The watchpoint tests: a window of 1200x1000 with the panel, the intensity or depth plane at
// 1:1 (512x128 at (209, 436)) and the memory window at its fixed first place over the top left.
constexpr const char* kWatchWindow = " --no-markers --zoom 1 --window 1200x1000";
constexpr int kWatchWidth = 1200, kWatchHeight = 1000, kPanel = 270;

Placement plane_placement() {
  return place_image({kWatchWidth, kWatchHeight, kWatchWidth, kWatchHeight, kPanel}, 512, 128, 1, 0, 0);
}

bool in_memory_window(int x, int y) {
  return x >= MemoryWindow::kX && x < MemoryWindow::kX + MemoryWindow::kWidth && y >= MemoryWindow::kY &&
         y < MemoryWindow::kY + MemoryWindow::kHeight;
}

const AddressRange& plane(Region region) {
  return address_map(BandLayout::utah(), MemoryContents::planes).range(region);
}

const test::WriteRecorder& uncontrolled() {
  static const test::WriteRecorder r = test::record_job(read_scene(test::fixture("scenes/teapot.toml")), BandLayout::utah());
  return r;
}

// The intensity word of the first pixel the teapot draws in band 1 (after the clears of bands 0
// and 1) that the window shows beside the memory window, visibly brighter than the clear.
ByteAddress teapot_intensity_word() {
  const test::WriteRecorder& u = uncontrolled();
  const AddressRange& intensity = plane(Region::intensity_plane);
  const Placement p = plane_placement();
  for (std::uint64_t i = 2u * 2 * 65536; i < u.writes.size(); ++i) {
    const test::RecordedWrite& w = u.writes[i];
    if (!intensity.contains(w.address) || w.old_word == w.new_word) continue;
    if (display_byte(IntensityWord::from_bits(w.new_word)) == 0) continue;
    const auto at = pixel_of(intensity, 512, w.address);
    if (!in_memory_window(p.x0 + at->x, p.y0 + at->line)) return w.address;
  }
  ADD_FAILURE() << "the teapot draws nothing visible in band 1";
  return 0;
}

// The words of `memory` that differ from the uncontrolled render's after `writes` writes.
int differing_from_replay(const Memory& memory, std::uint64_t writes) {
  Memory replayed;
  uncontrolled().replay(replayed, writes);
  int n = 0;
  for (WordIndex i = 0; i < memory.size_words(); ++i) n += memory.peek(i) != replayed.peek(i);
  return n;
}

std::string stop_line(const std::string& output) {
  const auto at = output.find("stopped: ");
  return at == std::string::npos ? "" : output.substr(at, output.find('\n', at) - at);
}

// The first write to a depth word is band 0's clear, 0177777 over the power-on 0. The watch
// stops before it: the dump holds the memory after exactly the writes before it.
TEST_F(ViewerWindow, WatchpointStopsAtTheFirstWriteToTheAddress) {
  const ByteAddress intensity_word = teapot_intensity_word();
  const ByteAddress a = plane(Region::depth_plane).first + (intensity_word - plane(Region::intensity_plane).first);
  const std::uint64_t first = *uncontrolled().first_write(a);
  const auto shot = dir / "watch.png", dump = dir / "watch.fb";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view depth" + kWatchWindow + " --watch " + octal(a) +
                                            " --print-stop --screenshot " + shot.string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const AddressMap& map = address_map(BandLayout::utah(), MemoryContents::planes);
  // The clock's time of the stop: band 0's clear so far, its FBCS and FBWA loads and the words
  // of the run up to the watched one (the device counts a transfer as it starts).
  std::array<DeviceTransfers, kBusUses> clear{};
  clear[static_cast<std::size_t>(BusUse::clear)] = {1, 1, 0, first + 1};
  EXPECT_EQ(stop_line(r.output), "stopped: watchpoint " + octal(a) + " (" + describe_address(map, a) +
                                     ") before write number " + std::to_string(first + 1) +
                                     ", which stores 0177777 over 0, at emulated time " +
                                     format_emulated_time(emulated_seconds(RenderStats{}, clear)));
  Memory stopped;
  load_memory_image(stopped, dump);
  EXPECT_EQ(stopped.peek(a / 2), 0) << "the watched write must not have landed";
  EXPECT_EQ(differing_from_replay(stopped, first), 0) << "the memory after exactly " << first << " writes";

  // One write later the word holds the cleared depth.
  const auto later = dir / "later.fb";
  const test::ProgramRun l = test::run_fb76("view " + scene() + " --view depth" + kWatchWindow + " --pause-at-write " +
                                            std::to_string(first + 1) + " --screenshot " + (dir / "later.png").string() +
                                            " --when-paused --dump " + later.string());
  ASSERT_EQ(l.status, 0) << l.output;
  Memory after;
  load_memory_image(after, later);
  EXPECT_EQ(after.peek(a / 2), 0177777);
  EXPECT_EQ(differing_from_replay(after, first + 1), 0);
}

// The intensity plane is cleared to the 0 it holds at power-on, so a change watch on a word
// the teapot covers passes the clears and stops at the teapot's first write there.
TEST_F(ViewerWindow, ChangeWatchStopsAtTheTeapotsFirstWriteToTheWord) {
  const ByteAddress a = teapot_intensity_word();
  const std::uint64_t change = *uncontrolled().first_write(a, 0, true);
  ASSERT_GT(*uncontrolled().first_write(a), 0u);
  ASSERT_LT(*uncontrolled().first_write(a), change) << "the clears write the word first";
  const auto dump = dir / "change.fb";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view intensity" + kWatchWindow + " --watch-range " +
                                            octal(a) + "-" + octal(a) + " --print-stop --screenshot " +
                                            (dir / "change.png").string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(stop_line(r.output).find("before write number " + std::to_string(change + 1) + " to " + octal(a)),
            std::string::npos) << r.output;
  Memory stopped;
  load_memory_image(stopped, dump);
  EXPECT_EQ(stopped.peek(a / 2), 0) << "the cleared word";
  EXPECT_EQ(differing_from_replay(stopped, change), 0);
}

// The memory window at the watched word, one write apart: the picture differs in that word's
// pixel alone, and the memory window shows the change.
TEST_F(ViewerWindow, MemoryWindowShowsTheWordAsTheWriteLands) {
  const ByteAddress a = teapot_intensity_word();
  const std::uint64_t change = *uncontrolled().first_write(a, 0, true);
  const auto shoot = [&](std::uint64_t writes, const std::string& name) {
    const auto shot = dir / (name + ".png");
    const test::ProgramRun r = test::run_fb76("view " + scene() + " --view intensity" + kWatchWindow + " --memory " +
                                              octal(a) + " --pause-at-write " + std::to_string(writes) +
                                              " --screenshot " + shot.string() + " --when-paused");
    EXPECT_EQ(r.status, 0) << r.output;
    return read_png(shot);
  };
  const Screenshot before = shoot(change, "memory-before"), after = shoot(change + 1, "memory-after");
  ASSERT_EQ(before.width, kWatchWidth);
  ASSERT_EQ(after.height, kWatchHeight);
  const Placement p = plane_placement();
  const auto at = pixel_of(plane(Region::intensity_plane), 512, a);
  const int px = p.x0 + at->x, py = p.y0 + at->line;
  int in_window = 0, elsewhere = 0;
  for (int y = 0; y < kWatchHeight; ++y)
    for (int x = 0; x < kWatchWidth - kPanel; ++x) {
      if (before.at(x, y) == after.at(x, y)) continue;
      if (in_memory_window(x, y)) {
        ++in_window;
      } else if (x != px || y != py) {
        ++elsewhere;
      }
    }
  EXPECT_NE(before.at(px, py), after.at(px, py)) << "the written pixel";
  EXPECT_EQ(elsewhere, 0);
  EXPECT_GT(in_window, 0) << "the memory window shows the word it holds";
}

// Held at a change watch, a word deposited from the memory window is in the memory (and so in
// the picture and the dump); nothing else has changed.
TEST_F(ViewerWindow, DepositsFromTheMemoryWindowWhileTheRenderHoldsStill) {
  const ByteAddress a = teapot_intensity_word();
  const std::uint64_t change = *uncontrolled().first_write(a, 0, true);
  const auto shot = dir / "deposit.png", dump = dir / "deposit.fb";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --view intensity" + kWatchWindow + " --watch-range " +
                                            octal(a) + "-" + octal(a) + " --memory " + octal(a) + " --deposit " + octal(a) +
                                            "=0177777 --screenshot " + shot.string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Memory held;
  load_memory_image(held, dump);
  EXPECT_EQ(held.peek(a / 2), 0177777);
  EXPECT_EQ(differing_from_replay(held, change), 1);
  const ViewImage image = map_view(held, BandLayout::utah(), View::intensity, ViewSettings{});
  const auto at = pixel_of(plane(Region::intensity_plane), 512, a);
  const std::size_t k = 4 * (static_cast<std::size_t>(at->line) * image.width + at->x);
  const Placement p = plane_placement();
  const std::array<std::uint8_t, 3> expected{image.rgba[k], image.rgba[k + 1], image.rgba[k + 2]};
  EXPECT_EQ(read_png(shot).at(p.x0 + at->x, p.y0 + at->line), expected);
  EXPECT_EQ(expected[0], 255) << "the deposited word is full intensity";
}

// A memory image: the deposit changes the window's copy (saved by --dump), never the file.
TEST_F(ViewerWindow, DepositsIntoAMemoryImageLeaveTheFileAlone) {
  const auto picture = dir / "t.png", image = dir / "t.fb", saved = dir / "saved.fb";
  ASSERT_EQ(test::run_fb76("render " + scene() + " -o " + picture.string() + " --dump " + image.string()).status, 0);
  Memory original;
  load_memory_image(original, image);
  const test::ProgramRun r = test::run_fb76("view " + image.string() + " --memory 0400010 --deposit 0400010=012345 --screenshot " +
                                            (dir / "shot.png").string() + " --after-frames 3 --dump " + saved.string());
  ASSERT_EQ(r.status, 0) << r.output;
  Memory copy, file;
  load_memory_image(copy, saved);
  load_memory_image(file, image);
  EXPECT_EQ(copy.peek(0400010 / 2), 012345);
  EXPECT_EQ(file.peek(0400010 / 2), original.peek(0400010 / 2));
}

// The live render runs on the emulated clock: a break at a time stops it there (the whole
// picture takes about 23 emulated minutes), with the clock's time in the panel's stop line.
TEST_F(ViewerWindow, BreakAtAnEmulatedTimeStopsTheRenderThere) {
  const auto shot = dir / "break.png", dump = dir / "break.fb";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --break-at-time 300 --print-stop --screenshot " +
                                            shot.string() + " --when-paused --dump " + dump.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("break at emulated time 5 min 0.0 s"), std::string::npos) << r.output;
  const auto at = r.output.find(", at emulated time ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("5 min 0.", at), std::string::npos) << r.output;  // stopped within the write
  // Five of 23 minutes in, the teapot is part-way: some of its pixels are drawn, not all.
  Memory paused;
  load_memory_image(paused, dump);
  Memory finished;
  run_job(read_scene(scene()), BandLayout::utah(), finished);
  int differing = 0;
  for (WordIndex w = 0; w < paused.size_words(); ++w) differing += paused.peek(w) != finished.peek(w);
  EXPECT_GT(differing, 1000);
}

// A memory image whose display picture the test knows: byte (x, y) = (7x + 13y) mod 256.
std::uint8_t known_byte(int x, int y) { return static_cast<std::uint8_t>((7 * x + 13 * y) % 256); }

std::filesystem::path known_display_dump(const std::filesystem::path& dir) {
  Memory m;
  const AddressRange& pic = address_map(BandLayout::utah(), MemoryContents::display).range(Region::display_picture);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; x += 2)
      m.poke(static_cast<WordIndex>(pic.first / 2 + (y * 512 + x) / 2),
             static_cast<std::uint16_t>(known_byte(x, y) | known_byte(x + 1, y) << 8));
  const auto path = dir / "known.fb";
  save_memory_image(m, path);
  save_dump_description({"utah", MemoryContents::display, 0, std::nullopt}, path);
  return path;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits (bounded, for slow sanitizer builds) until the log holds `text`.
bool wait_for_log(const std::filesystem::path& log, const std::string& text, int seconds = 120) {
  for (int k = 0; k < seconds * 20; ++k) {
    if (read_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

int frames_in(const std::filesystem::path& log) {
  const std::string text = read_text(log);
  int n = 0;
  for (std::size_t at = text.find("frame "); at != std::string::npos; at = text.find("frame ", at + 1)) ++n;
  return n;
}

// A thread's time on a CPU so far, in nanoseconds: the first field of its schedstat, which the
// scheduler keeps exactly (the tick counts of stat are sampled, and a thread that wakes briefly
// under load can be charged whole ticks it did not use).
long long thread_nanoseconds(const std::filesystem::path& task) {
  std::istringstream fields(read_text(task / "schedstat"));
  long long ns = 0;
  fields >> ns;
  return ns;
}

#if defined(__SANITIZE_THREAD__)  // g++
#define FB76_UNDER_TSAN 1
#elif defined(__has_feature)      // clang
#if __has_feature(thread_sanitizer)
#define FB76_UNDER_TSAN 1
#endif
#endif

// A process's time on a CPU so far, in nanoseconds: all its threads'. Under ThreadSanitizer the
// runtime's own background thread (unnamed, like the program's) takes about 1 % of a core in any
// process, whatever it does (6 ticks in 5 s measured while the window was blocked in its wait,
// its main thread taking none): there the window's own thread, the main one, is measured.
long long cpu_nanoseconds(pid_t pid) {
  const std::filesystem::path proc = "/proc/" + std::to_string(pid);
#if defined(FB76_UNDER_TSAN)
  return thread_nanoseconds(proc / "task" / std::to_string(pid));
#else
  long long ns = 0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator(proc / "task", ec)) ns += thread_nanoseconds(task.path());
  return ns;
#endif
}

// An idle window blocks on events: over three seconds it draws no frame and takes under 1 % of
// a core, for a render held paused, for a memory image, and for an orbit whose camera rests
// (its render thread waits for a camera once the first picture is made).
TEST_F(ViewerWindow, AnIdleWindowDrawsNothingAndTakesNoCpu) {
  const auto dump = known_display_dump(dir.path());
  const std::vector<std::vector<std::string>> runs = {
      {"view", scene(), "--paused", "--print-frames", "--window", "500x400"},
      {"view", dump.string(), "--print-frames", "--window", "500x400"},
      {"view", scene(), "--orbit", "--print-frames", "--window", "500x400"}};
  // All at once, over the same three seconds.
  std::vector<std::unique_ptr<test::StartedProgram>> programs;
  std::vector<std::filesystem::path> logs;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    logs.push_back(dir / ("idle-" + std::to_string(k) + ".log"));
    programs.push_back(std::make_unique<test::StartedProgram>(runs[k], std::vector<std::string>{}, logs[k]));
    ASSERT_TRUE(programs[k]->started());
  }
  for (const auto& log : logs) ASSERT_TRUE(wait_for_log(log, "frame 3\n")) << read_text(log);
  // Start-up is over once a whole second passes without a frame and with under 5 % of a core
  // used by each (the window's first events, the render thread's halt at its first write and the
  // orbit's first picture come when a loaded machine gets to them: under AddressSanitizer in a
  // busy CI the orbit's first picture takes seconds, during which its window draws nothing).
  for (int k = 0, settled = 0; k < 120 && settled < 1; ++k) {
    std::vector<int> counts;
    std::vector<long long> cpu;
    for (std::size_t j = 0; j < logs.size(); ++j)
      counts.push_back(frames_in(logs[j])), cpu.push_back(cpu_nanoseconds(programs[j]->pid()));
    std::this_thread::sleep_for(std::chrono::seconds(1));
    settled = 1;
    for (std::size_t j = 0; j < logs.size(); ++j)
      settled &= counts[j] == frames_in(logs[j]) && cpu_nanoseconds(programs[j]->pid()) - cpu[j] < 50'000'000;
  }
  std::vector<int> frames;
  std::vector<long long> before;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    frames.push_back(frames_in(logs[k]));
    before.push_back(cpu_nanoseconds(programs[k]->pid()));
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  // All read before any window closes: a closing window moves the focus, an event for the others.
  std::vector<long long> used;
  for (std::size_t k = 0; k < runs.size(); ++k) used.push_back(cpu_nanoseconds(programs[k]->pid()) - before[k]);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(frames_in(logs[k]), frames[k]) << "frames drawn while idle: " << runs[k][1];
    const double share = static_cast<double>(used[k]) / 3e9;
    EXPECT_LT(share, 0.01) << runs[k][1] << ": " << static_cast<double>(used[k]) / 1e6 << " ms of CPU in 3 s";
  }
  for (const auto& p : programs) {
    p->signal(SIGTERM);
    p->wait_for_exit();
  }
}

TEST_F(ViewerWindow, RejectsContradictoryOptions) {
  const auto dump = known_display_dump(dir.path());
  const std::string shot = " --screenshot " + (dir / "s.png").string();
  const std::pair<std::string, std::string> cases[] = {
      {"view " + scene() + shot + " --when-paused", "--when-paused: nothing would pause the render"},
      {"view " + scene() + shot + " --paused", "waits for the render to finish"},
      {"view " + scene() + shot + " --when-done --watch 0400000", "waits for the render to finish"},
      {"view " + dump.string() + shot + " --when-paused", "a memory image never pauses"},
      {"view " + dump.string() + " --band 7 --contents planes", "--band 7: the layout has bands 0 to 3"},
      {"view " + scene() + " --band 1", "--band and --contents describe a memory image"},
      {"view " + dump.string() + " --arith fp11", "--arith chooses a render's arithmetic"},
      {"view " + scene() + " --arith fp12", "--arith: fp12 not in"},
      {"view " + dump.string() + " --compare difference", "--compare needs a --reference"},
      {"view " + dump.string() + " --zoom 1/3", "--zoom 1/3: expected 1/4, 1/2 or a whole number"},
      {"view " + dump.string() + " --keys plus,bogus", "--keys: unknown key 'bogus'"},
  };
  for (const auto& [args, message] : cases) {
    const test::ProgramRun r = test::run_fb76(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  // A description naming a band the layout does not have: its file and line.
  std::ofstream(dump.string() + ".toml") << "layout = \"utah\"\ncontents = \"planes\"\nband = 9\n";
  const test::ProgramRun r = test::run_fb76("view " + dump.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("known.fb.toml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("band 9 does not exist: the utah layout has bands 0 to 3"), std::string::npos) << r.output;
}

// The expected window picture of the known image at a placement: each device pixel shows the
// picture pixel floor((device - corner) / zoom).
int mismatches_at(const Screenshot& shot, const Placement& p, int canvas_width, int canvas_left = 0) {
  int bad = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = canvas_left; x < canvas_left + canvas_width; ++x) {
      const int ix = static_cast<int>(std::floor((x + 0.5 - p.x0) / p.zoom));
      const int iy = static_cast<int>(std::floor((y + 0.5 - p.y0) / p.zoom));
      if (ix < 0 || iy < 0 || ix >= 512 || iy >= 512) continue;
      const std::uint8_t b = known_byte(ix, iy);
      if (shot.at(x, y) != std::array<std::uint8_t, 3>{b, b, b} && ++bad <= 5)
        ADD_FAILURE() << "window pixel (" << x << ", " << y << ") should show picture pixel (" << ix << ", " << iy << ")";
    }
  return bad;
}

int inspected_x(const std::string& output) {
  const auto at = output.find("inspect: pixel (");
  return at == std::string::npos ? -1 : std::stoi(output.substr(at + 16));
}

// + zooms about the cursor: the pixel the inspector reads under it is the same at 2 and at 4,
// and the window shows the picture at the placement that keeps it there.
TEST_F(ViewerWindow, ZoomsAboutTheCursor) {
  const auto dump = known_display_dump(dir.path());
  const std::string common = "view " + dump.string() + " --no-panel --window 600x500 --cursor 150,120 --print-inspection ";
  const test::ProgramRun at2 = test::run_fb76(common + "--zoom 2 --screenshot " + (dir / "z2.png").string() + " --after-frames 4");
  const test::ProgramRun at4 = test::run_fb76(common + "--zoom 2 --keys plus,plus --screenshot " + (dir / "z4.png").string() +
                                              " --after-frames 4");
  ASSERT_EQ(at2.status, 0) << at2.output;
  ASSERT_EQ(at4.status, 0) << at4.output;
  const auto line = [](const std::string& out) { return out.substr(out.find("inspect: pixel"), out.find('\n', out.find("inspect: pixel")) - out.find("inspect: pixel")); };
  EXPECT_EQ(line(at2.output), line(at4.output));
  // The screenshot: where the arithmetic of zoom_about puts the picture, exactly.
  const WindowMetrics w{600, 500, 600, 500, 0};
  Placement p = place_image(w, 512, 512, 2, 0, 0);
  for (const double z : {3.0, 4.0}) {
    const Pan pan = zoom_about(w, p, 512, 512, z, 150, 120);
    p = place_image(w, 512, 512, z, pan.x, pan.y);
  }
  const Screenshot shot = read_png(dir / "z4.png");
  EXPECT_EQ(mismatches_at(shot, p, 600), 0);
  const int x = inspected_x(at4.output);
  EXPECT_EQ(x, static_cast<int>(std::floor((150.0 - p.x0) / 4)));
}

// Below 1:1 a small window shows the whole 512x512 picture: at 1/2 by fitting, at 1/4 after -.
TEST_F(ViewerWindow, ZoomsBelowOneToOne) {
  const auto dump = known_display_dump(dir.path());
  for (const auto& [keys, zoom] : {std::pair<std::string, double>{"", 0.5}, {" --keys minus", 0.25}}) {
    const auto shot = dir / "small.png";
    const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --no-panel --window 400x300 --cursor 123,100" + keys +
                                              " --screenshot " + shot.string() + " --after-frames 4");
    ASSERT_EQ(r.status, 0) << r.output;
    const WindowMetrics w{400, 300, 400, 300, 0};
    Placement p = place_image(w, 512, 512, 0.5, 0, 0);
    if (zoom != 0.5) {
      const Pan pan = zoom_about(w, p, 512, 512, zoom, 123, 100);
      p = place_image(w, 512, 512, zoom, pan.x, pan.y);
    }
    EXPECT_EQ(p.width, static_cast<int>(512 * zoom));
    EXPECT_EQ(mismatches_at(read_png(shot), p, 400), 0) << "zoom " << zoom;
  }
}

// A content scale of 2 (faked: Xvfb reports 1): the window has twice the pixels, the panel is
// twice as wide, and the picture at 1:1 is exact beside it.
TEST_F(ViewerWindow, FollowsAContentScaleOfTwo) {
  const auto dump = known_display_dump(dir.path());
  const auto shot = dir / "scale2.png";
  const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --content-scale 2 --window 600x400 --zoom 1 --screenshot " +
                                            shot.string() + " --after-frames 4");
  ASSERT_EQ(r.status, 0) << r.output;
  const Screenshot s = read_png(shot);
  ASSERT_EQ(s.width, 1200);
  ASSERT_EQ(s.height, 800);
  const WindowMetrics w{1200, 800, 1200, 800, 540};
  EXPECT_EQ(mismatches_at(s, place_image(w, 512, 512, 1, 0, 0), 660), 0);
  const auto canvas = s.at(640, 10), panel = s.at(680, 790);
  EXPECT_NE(canvas, panel) << "the panel starts 540 pixels from the right";
}

// Docked at the left, the panel moves the canvas: the picture is exact beside it.
TEST_F(ViewerWindow, DocksThePanelAtTheLeft) {
  const auto dump = known_display_dump(dir.path());
  const auto shot = dir / "left.png";
  const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --dock left --window 800x560 --zoom 1 --screenshot " +
                                            shot.string() + " --after-frames 4");
  ASSERT_EQ(r.status, 0) << r.output;
  const Screenshot s = read_png(shot);
  const WindowMetrics w{800, 560, 800, 560, 270, true};
  EXPECT_EQ(mismatches_at(s, place_image(w, 512, 512, 1, 0, 0), 530, 270), 0);
  EXPECT_NE(s.at(5, 550), s.at(275, 2)) << "the panel at the left, the canvas's background beside it";
}

// At zoom 16 each pixel carries its value in the dot font, exactly where label_dots puts it;
// at 8, none.
TEST_F(ViewerWindow, DrawsValueLabelsAtZoomSixteen) {
  const auto dump = known_display_dump(dir.path());
  for (const auto& [zoom, base] : {std::pair<int, NumberBase>{16, NumberBase::octal}, {16, NumberBase::decimal}, {8, NumberBase::octal}}) {
    const auto shot = dir / "labels.png";
    const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --no-panel --window 400x300 --zoom " +
                                              std::to_string(zoom) + (base == NumberBase::decimal ? " --decimal" : "") +
                                              " --screenshot " + shot.string() + " --after-frames 4");
    ASSERT_EQ(r.status, 0) << r.output;
    const Screenshot s = read_png(shot);
    const Placement p = place_image(WindowMetrics{400, 300, 400, 300, 0}, 512, 512, zoom, 0, 0);
    ValuePlane bytes;
    bytes.largest = 255;
    int labelled = 0, bad = 0;
    for (int iy = 0; iy < 512; ++iy)
      for (int ix = 0; ix < 512; ++ix) {
        const int cx = p.x0 + ix * zoom, cy = p.y0 + iy * zoom;
        if (cx < 0 || cy < 0 || cx + zoom > 400 || cy + zoom > 300) continue;
        const std::uint8_t b = known_byte(ix, iy);
        const std::uint8_t ink = b >= 128 ? 0 : 255;
        std::vector<bool> dot(static_cast<std::size_t>(zoom * zoom));
        if (zoom >= 16)
          for (const LabelDot& d : label_dots(value_text(b, bytes, base), zoom))
            for (int y = d.y; y < d.y + d.size; ++y)
              for (int x = d.x; x < d.x + d.size; ++x) dot[static_cast<std::size_t>(y * zoom + x)] = true;
        for (int y = 0; y < zoom; ++y)
          for (int x = 0; x < zoom; ++x) {
            const std::uint8_t v = dot[static_cast<std::size_t>(y * zoom + x)] ? ink : b;
            bad += s.at(cx + x, cy + y) != std::array<std::uint8_t, 3>{v, v, v};
          }
        ++labelled;
      }
    EXPECT_GT(labelled, 10);
    EXPECT_EQ(bad, 0) << "zoom " << zoom;
  }
}

// The statistics of a known depth plane: three drawn words, of the whole plane and of a dragged
// rectangle, printed as the panel shows them.
TEST_F(ViewerWindow, PrintsTheStatisticsOfAKnownPlane) {
  Memory m;
  const AddressRange& d = plane(Region::depth_plane);
  for (WordIndex i = d.first / 2; i <= d.last / 2; ++i) m.poke(i, 0xFFFF);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 10, 5) / 2), 100);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 11, 5) / 2), 1000);
  m.poke(static_cast<WordIndex>(pixel_address(d, 512, 300, 100) / 2), 040000);
  const auto dump = dir / "depth.fb";
  save_memory_image(m, dump);
  save_dump_description({"utah", MemoryContents::planes, 1, std::nullopt}, dump);
  const std::string common = "view " + dump.string() + " --view depth --window 800x560 --print-statistics --screenshot " +
                             (dir / "st.png").string() + " --after-frames 4";
  const test::ProgramRun whole = test::run_fb76(common);
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_NE(whole.output.find("statistics: the whole depth plane\nstatistics: pixels 65536, drawn 3 (not 177777)\n"
                              "statistics: min 000144, max 040000, mean 5828.000 (decimal)"),
            std::string::npos) << whole.output;
  const test::ProgramRun part = test::run_fb76(common + " --select 11,9,0,0 --decimal");
  ASSERT_EQ(part.status, 0) << part.output;
  EXPECT_NE(part.output.find("statistics: rectangle (0, 0) - (11, 9)\nstatistics: pixels 120, drawn 2 (not 65535)\n"
                             "statistics: min 100, max 1000, mean 550.000 (decimal)"),
            std::string::npos) << part.output;
}

// The difference with the picture itself is black everywhere; with one pixel changed in the
// reference, that pixel alone shows, and the inspector there gives both values.
TEST_F(ViewerWindow, ComparesWithAReferencePicture) {
  const auto dump = known_display_dump(dir.path());
  std::vector<std::uint8_t> bytes(512 * 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) bytes[static_cast<std::size_t>(y * 512 + x)] = known_byte(x, y);
  export_png8(dir / "same.png", 512, 512, 1, bytes);
  bytes[static_cast<std::size_t>(200 * 512 + 100)] = static_cast<std::uint8_t>(known_byte(100, 200) + 9);
  export_png8(dir / "one.png", 512, 512, 1, bytes);
  const Placement p = place_image(WindowMetrics{600, 600, 600, 600, 0}, 512, 512, 1, 0, 0);
  for (const std::string reference : {"same.png", "one.png"}) {
    const auto shot = dir / "diff.png";
    const test::ProgramRun r = test::run_fb76("view " + dump.string() + " --reference " + (dir / reference).string() +
                                              " --compare difference --no-panel --zoom 1 --window 600x600 --cursor " +
                                              std::to_string(p.x0 + 100) + ".5," + std::to_string(p.y0 + 200) +
                                              ".5 --print-inspection --screenshot " + shot.string() + " --after-frames 4");
    ASSERT_EQ(r.status, 0) << r.output;
    const Screenshot s = read_png(shot);
    int lit = 0;
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x)
        if (s.at(p.x0 + x, p.y0 + y) != std::array<std::uint8_t, 3>{0, 0, 0}) {
          ++lit;
          EXPECT_TRUE(reference == "one.png" && x == 100 && y == 200) << reference << ": (" << x << ", " << y << ")";
        }
    const int m = known_byte(100, 200);
    if (reference == "same.png") {
      EXPECT_EQ(lit, 0);
      EXPECT_NE(r.output.find("inspect: difference: 0"), std::string::npos) << r.output;
    } else {
      EXPECT_EQ(lit, 1);
      EXPECT_NE(r.output.find("inspect: memory: display byte " + std::to_string(m) + "\ninspect: reference: display byte " +
                              std::to_string(m + 9) + "\ninspect: difference: -9"),
                std::string::npos) << r.output;
    }
  }
}

// Esc closes the help overlay first; a second Esc closes the window.
TEST_F(ViewerWindow, EscClosesTheHelpFirst) {
  const auto dump = known_display_dump(dir.path());
  const auto shot = dir / "help.png";
  const std::string common = "view " + dump.string() + " --no-panel --zoom 1 --window 600x600 --show-help --screenshot " +
                             shot.string() + " --after-frames 6 --keys ";
  const test::ProgramRun once = test::run_fb76(common + "esc");
  ASSERT_EQ(once.status, 0) << once.output;
  ASSERT_TRUE(std::filesystem::exists(shot)) << "one Esc closed the window";
  Memory m;
  load_memory_image(m, dump);
  EXPECT_EQ(compare(read_png(shot), m, View::display, ViewSettings{}), 0) << "the help is closed";
  std::filesystem::remove(shot);
  const test::ProgramRun twice = test::run_fb76(common + "esc,esc");
  EXPECT_EQ(twice.status, 0) << twice.output;
  EXPECT_FALSE(std::filesystem::exists(shot)) << "the second Esc closes the window before the screenshot";
}

// A small scene of its own, rendered quickly, for the reload tests.
std::filesystem::path write_small_scene(const std::filesystem::path& dir, const std::string& shade) {
  const auto path = dir / "small.toml";
  std::ofstream(path) << "[camera]\neye = [0.0, -20.0, 10.0]\nlook_at = [0.0, 8.0, 0.0]\nup = [0.0, 0.0, 1.0]\nfov = 40.0\n\n"
                         "[light]\ndirection = [0.0, -0.3, 1.0]\nambient = 0.1\n\n[[object]]\npatches = \""
                      << test::fixture("plane.txt").string() << "\"\nshade = " << shade << "\n";
  return path;
}

std::unique_ptr<Memory> rendered(const std::filesystem::path& scene_path) {
  auto m = std::make_unique<Memory>();
  run_job(read_scene(scene_path), BandLayout::utah(), *m);
  return m;
}

int differing(const Memory& a, const Memory& b) {
  int n = 0;
  for (WordIndex i = 0; i < a.size_words(); ++i) n += a.peek(i) != b.peek(i);
  return n;
}

// Edited on disk while the window is open, the scene renders again: the memory then is the
// edited scene's render.
TEST_F(ViewerWindow, ReloadsTheSceneWhenItChanges) {
  const auto scene_path = write_small_scene(dir.path(), "0.9");
  const auto first = rendered(scene_path);
  const auto log = dir / "reload.log", dump = dir / "reload.fb";
  test::StartedProgram p({"view", scene_path.string(), "--after-reloads", "1", "--screenshot", (dir / "r.png").string(),
                          "--when-done", "--dump", dump.string()}, {}, log);
  ASSERT_TRUE(wait_for_log(log, "the render finished")) << read_text(log);
  write_small_scene(dir.path(), "0.4");
  ASSERT_TRUE(wait_for_log(log, "fb76: screenshot")) << read_text(log);
  EXPECT_EQ(p.wait_for_exit(), 0) << read_text(log);
  EXPECT_NE(read_text(log).find("fb76: reloaded " + scene_path.string()), std::string::npos) << read_text(log);
  Memory shown;
  load_memory_image(shown, dump);
  const auto edited = rendered(scene_path);
  EXPECT_GT(differing(*first, *edited), 1000) << "the edit changes the picture";
  EXPECT_EQ(differing(shown, *edited), 0);
  EXPECT_NE(read_text(description_path(dump)).find("(written by fb76 view --dump)"), std::string::npos);
}

// An edit that does not read keeps the last picture, with the error (file:line) in the window.
TEST_F(ViewerWindow, AnInvalidEditKeepsTheLastPicture) {
  const auto scene_path = write_small_scene(dir.path(), "0.9");
  const auto first = rendered(scene_path);
  const auto log = dir / "bad.log", dump = dir / "bad.fb", shot = dir / "bad.png";
  test::StartedProgram p({"view", scene_path.string(), "--no-panel", "--window", "700x600", "--after-reloads", "1",
                          "--screenshot", shot.string(), "--when-done", "--dump", dump.string()}, {}, log);
  ASSERT_TRUE(wait_for_log(log, "the render finished")) << read_text(log);
  std::ofstream(scene_path) << "[camera]\neye = [0.0, -20.0\n";
  ASSERT_TRUE(wait_for_log(log, "fb76: screenshot")) << read_text(log);
  EXPECT_EQ(p.wait_for_exit(), 0) << read_text(log);
  EXPECT_NE(read_text(log).find(scene_path.string() + ":2"), std::string::npos) << read_text(log);
  Memory shown;
  load_memory_image(shown, dump);
  EXPECT_EQ(differing(shown, *first), 0) << "the last good picture";
  const Screenshot s = read_png(shot);
  int banner = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) banner += s.at(x, y) == std::array<std::uint8_t, 3>{120, 20, 20};
  EXPECT_GT(banner, 2000) << "the error is shown in the window";
}

}  // namespace
}  // namespace fb76
