// The live viewer: a GLFW window (OpenGL 2.1, Dear ImGui panel) that shows the frame buffer
// memory while the render thread writes it, as the 1976 monitor did, with the tools people
// who inspect frame buffers rely on. It reads the memory (peek) and talks to the render through
// a RunControl; it writes the memory only by a deposit from its memory window, and only while
// the render holds still or is over.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "emu/run_control.hpp"
#include "emu/viewer/live_render.hpp"
#include "emu/viewer/orbit_session.hpp"
#include "emu/viewer/pixel_inspector.hpp"
#include "emu/viewer/plane_statistics.hpp"
#include "emu/viewer/reference_comparison.hpp"
#include "emu/viewer/view_mapping.hpp"
#include "framebuffer/band_layout.hpp"
#include "framebuffer/memory.hpp"

namespace fb76 {

enum class ScreenshotWhen { never, after_frames, when_done, when_paused };

struct ViewerOptions {
  View view = View::intensity;
  bool view_chosen = false;  // false: switch to the display picture when the render finishes
  ViewSettings settings;
  double zoom = 0;           // 0: the largest that fits; else 1/4, 1/2, 1, 2 ... 32
  int window_width = 800, window_height = 560;
  double content_scale = 0;  // 0: the monitor's (GLFW's content scale); else this one
  bool panel = true;
  bool panel_left = false;   // dock the panel at the left of the window
  bool labels = true;        // the value labels at zoom 16 and more
  NumberBase base = NumberBase::octal;
  Compare compare = Compare::memory;
  std::vector<int> keys;     // GLFW keys pressed one a frame once the window has settled (--keys)
  std::optional<PixelRect> select;  // a rectangle for the statistics, as if dragged
  bool print_frames = false;     // print a line for every frame drawn
  bool print_statistics = false; // print the statistics with the scripted screenshot
  int after_reloads = 0;         // the scripted screenshot waits for this many reloads
  bool markers = true;
  bool help = false;         // the help overlay at start
  std::string title = "fb76";
  std::filesystem::path screenshot;  // for --screenshot
  ScreenshotWhen when = ScreenshotWhen::never;
  int after_frames = 1;
  std::filesystem::path dump;        // memory image saved with the scripted screenshot
  std::optional<std::pair<double, double>> cursor;  // put the cursor there (screen coordinates)
  bool print_inspection = false;     // print the inspector's lines with the scripted screenshot
  bool print_stop = false;           // print why the machine stopped, at each halt
  std::optional<ByteAddress> memory_at;  // open the memory window around this address
  bool follow_inspector = false;     // the memory window follows the inspector's pixel
  struct Deposit {
    ByteAddress address;
    std::uint16_t word;
  };
  std::vector<Deposit> deposits;     // made from the memory window as soon as the machine allows
};

// What the viewer knows of the memory besides its words.
struct MemoryInfo {
  BandLayout layout = BandLayout::utah();
  MemoryContents contents = MemoryContents::planes;  // before the render finishes
  int band = 0;  // for a memory image of a band
  std::optional<DepthMapping> depth;
  bool live = false;  // a render is running (contents become display when it finishes)
  const ReferencePicture* reference = nullptr;  // --reference
};

// The GLFW key of a name in --keys ("plus", "minus", "esc", "tab", "space", "f1", "f5", "left",
// "right", "up", "down", "pageup", "pagedown", a letter or a digit); nullopt for others.
std::optional<int> key_named(const std::string& name);

// True when an X11 or Wayland display is named in the environment.
bool display_available();

// Runs the window until it is closed (or the scripted screenshot is taken, or a scripted orbit
// is over). `live`: the render being shown, to reload (nullptr for a memory image). `orbit`:
// the orbit (then `memory` is the one its finished pictures are taken into, and a left drag
// orbits, the wheel dollies). Returns the exit status: 0, or 1 when the window could not be
// opened, a screenshot or an orbit's picture not written.
int run_viewer(Memory& memory, MemoryInfo info, RunControl* control, LiveRender* live, const ViewerOptions& options,
               OrbitSession* orbit = nullptr);

}  // namespace fb76
