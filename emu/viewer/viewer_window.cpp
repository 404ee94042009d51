#include "emu/viewer/viewer_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "emu/dump_description.hpp"
#include "emu/layout_names.hpp"
#include "emu/stop_description.hpp"
#include "emu/viewer/machine_panel.hpp"
#include "emu/viewer/memory_rows.hpp"
#include "emu/viewer/memory_window.hpp"
#include "emu/viewer/value_label.hpp"
#include "emu/viewer/viewer_keys.hpp"
#include "emu/viewer/viewport.hpp"
#include "framebuffer/memory_image.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_export.hpp"

namespace fb76 {

bool display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

std::optional<int> key_named(const std::string& name) {
  static const std::pair<const char*, int> named[] = {
      {"plus", GLFW_KEY_EQUAL}, {"minus", GLFW_KEY_MINUS}, {"esc", GLFW_KEY_ESCAPE}, {"tab", GLFW_KEY_TAB},
      {"space", GLFW_KEY_SPACE}, {"f1", GLFW_KEY_F1}, {"f5", GLFW_KEY_F5}, {"left", GLFW_KEY_LEFT},
      {"right", GLFW_KEY_RIGHT}, {"up", GLFW_KEY_UP}, {"down", GLFW_KEY_DOWN}, {"pageup", GLFW_KEY_PAGE_UP},
      {"pagedown", GLFW_KEY_PAGE_DOWN}, {"[", GLFW_KEY_LEFT_BRACKET}, {"]", GLFW_KEY_RIGHT_BRACKET}};
  for (const auto& [n, key] : named)
    if (name == n) return key;
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_A + (std::toupper(static_cast<unsigned char>(name[0])) - 'A');
  if (name.size() == 1 && std::isdigit(static_cast<unsigned char>(name[0]))) return GLFW_KEY_0 + (name[0] - '0');
  return std::nullopt;
}

namespace {

constexpr double kFrameSeconds = 1.0 / 60;  // the display refresh, never once per write
constexpr double kInputPollSeconds = 0.5;  // how often the scene's files are looked at
constexpr int kPanelWidth = 270;            // screen coordinates at content scale 1
constexpr int kFramesAfterInput = 3;        // Dear ImGui settles its layout over a few frames

// What a frame is drawn from: when none of it changes, and no input comes, nothing is drawn.
struct FrameKey {
  RunState state;
  bool halted;
  std::uint64_t writes, stop_sequence;
  int band;
  std::int64_t patch;
  std::uint64_t orbit_picture;  // the orbit's picture shown (0 without an orbit)
  bool operator==(const FrameKey&) const = default;
};

class ViewerWindow {
 public:
  ViewerWindow(Memory& memory, MemoryInfo info, RunControl* control, LiveRender* live, const ViewerOptions& options,
               OrbitSession* orbit)
      : memory_(memory), info_(std::move(info)), control_(control), live_(live), orbit_(orbit), options_(options),
        view_(options.view), settings_(options.settings), panel_(options.panel), panel_left_(options.panel_left),
        markers_(options.markers), help_(options.help), labels_(options.labels), base_(options.base),
        compare_(options.compare), selection_(options.select), memory_window_(options.memory_at, options.follow_inspector) {}

  int run();
  // Any input or change of the window: draw the next frames.
  void woken() { redraw_ = kFramesAfterInput; }

 private:
  bool open();
  void set_up_scale();
  void close();
  RunControl::Snapshot machine() const;
  FrameKey key_of(const RunControl::Snapshot& s) const;
  void wait_for_events(const RunControl::Snapshot& s);
  void frame(const RunControl::Snapshot& s);
  double fb_ratio() const;
  WindowMetrics metrics() const;
  Placement placement() const;
  void shown_picture();
  void upload(const ViewImage& image);
  void draw_image(const Placement& p);
  void draw_labels(const Placement& p);
  ImVec2 to_screen(const Placement& p, double x, double y) const;
  void draw_markers(const Placement& p, const RunControl::Snapshot& s);
  void draw_pinned_and_selection(const Placement& p);
  void draw_panel(const RunControl::Snapshot& s, const std::optional<Inspection>& inspection);
  void draw_view_section();
  void draw_orbit_section();
  void take_orbit_picture();
  void orbit_drawn(double frame_began, double frame_began_cpu);
  void draw_statistics();
  void draw_reload_error();
  void draw_memory_window(const RunControl::Snapshot& s, const std::optional<Inspection>& inspection);
  void print_new_stop(const RunControl::Snapshot& s);
  void print_end(const RunControl::Snapshot& s);
  void scripted_deposits(const RunControl::Snapshot& s);
  void scripted_keys();
  const AddressMap& map() const { return address_map(info_.layout, info_.contents); }
  void draw_help();
  std::optional<Inspection> inspection(const Placement& p) const;
  std::vector<std::string> inspection_lines(const Inspection& in) const;
  bool comparing() const { return info_.reference && compare_ != Compare::memory && comparable(view_); }
  bool save_screenshot(const std::filesystem::path& path);
  bool scripted_shot_due(const RunControl::Snapshot& s) const;
  void finish_scripted_shot(const std::optional<Inspection>& inspection);
  std::vector<std::string> statistics_lines() const;
  void on_key(int key);
  void on_mouse_button(int button, int action, int mods);
  void on_scroll(double dy);
  void zoom_to(double zoom);
  void follow_drag();
  void set_view(View v) { view_ = v, view_chosen_ = true; }
  void auto_depth_range();
  void reload();
  void watch_inputs();
  std::optional<ImagePixel> write_pixel(ByteAddress address) const;
  std::optional<ImagePixel> cursor_pixel() const;

  Memory& memory_;
  MemoryInfo info_;
  RunControl* control_;
  LiveRender* live_;
  OrbitSession* orbit_;
  const ViewerOptions& options_;
  GLFWwindow* window_ = nullptr;
  GLuint texture_ = 0;
  int texture_width_ = 0, texture_height_ = 0;
  double ui_scale_ = 1;  // the content scale, in screen coordinates

  View view_;
  bool view_chosen_ = options_.view_chosen;
  ViewSettings settings_;
  bool panel_, panel_left_, markers_, help_, labels_;
  NumberBase base_;
  Compare compare_;
  double zoom_ = 0;  // 0 until the first frame fits it
  int pan_x_ = 0, pan_y_ = 0;
  bool dragging_ = false, dragged_ = false;
  double drag_x_ = 0, drag_y_ = 0;
  bool selecting_ = false;
  ImagePixel select_from_{0, 0};
  std::optional<PixelRect> selection_;
  std::optional<ImagePixel> pinned_;
  MemoryWindow memory_window_;
  MachinePanel machine_;
  std::uint64_t printed_stop_ = 0;  // the sequence number of the last halt printed
  bool printed_end_ = false;
  bool deposited_ = false;          // the scripted deposits are made
  std::size_t keys_done_ = 0;       // of the scripted keys
  int frames_ = 0;
  int reloaded_at_frame_ = -1000;
  int redraw_ = kFramesAfterInput;  // frames still to draw whatever changes
  std::optional<FrameKey> drawn_;   // what the last frame was drawn from
  double inputs_seen_at_ = 0;
  int screenshot_number_ = 0;
  bool close_ = false;
  int status_ = 0;
  ViewImage last_image_;
  ValuePlane values_;  // the numbers behind last_image_
  std::optional<std::filesystem::path> screenshot_pending_;  // the P key's
};

ViewerWindow* self(GLFWwindow* w) { return static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w)); }

void wake(GLFWwindow* w) {
  if (ViewerWindow* v = self(w)) v->woken();
}

bool ViewerWindow::open() {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  set_up_scale();
  window_ = glfwCreateWindow(static_cast<int>(std::lround(options_.window_width * ui_scale_)),
                             static_cast<int>(std::lround(options_.window_height * ui_scale_)), options_.title.c_str(),
                             nullptr, nullptr);
  if (!window_) return false;
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  // Where the framebuffer has more pixels than the window (macOS, Wayland), the system scales
  // the window itself: the window keeps the size asked for, and the panel only the remainder.
  if (const double ratio = fb_ratio(); ratio > 1 && ui_scale_ > 1) {
    ui_scale_ = std::max(1.0, ui_scale_ / ratio);
    glfwSetWindowSize(window_, static_cast<int>(std::lround(options_.window_width * ui_scale_)),
                      static_cast<int>(std::lround(options_.window_height * ui_scale_)));
  }
  // Our callbacks first: ImGui's backend chains to them.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    wake(w);
    if (action != GLFW_RELEASE && !ImGui::GetIO().WantCaptureKeyboard) self(w)->on_key(key);
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    wake(w);
    if (!ImGui::GetIO().WantCaptureMouse || action == GLFW_RELEASE) self(w)->on_mouse_button(button, action, mods);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    wake(w);
    if (!ImGui::GetIO().WantCaptureMouse) self(w)->on_scroll(dy);
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { wake(w); });
  glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { wake(w); });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { wake(w); });
  glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { wake(w); });
  glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { wake(w); });
  glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { wake(w); });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // leave no imgui.ini behind
  ImGui::StyleColorsDark();
  // The font drawn at the content scale (crisp), and every size of the style with it.
  ImFontConfig font;
  font.SizePixels = static_cast<float>(13 * ui_scale_);
  io.Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(static_cast<float>(ui_scale_));
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL2_Init();
  glGenTextures(1, &texture_);
  if (options_.cursor) glfwSetCursorPos(window_, options_.cursor->first, options_.cursor->second);
  return true;
}

// The primary monitor's content scale as GLFW reports it (or --content-scale): the window, its
// font and its panel grow with it (X11 and Windows count window sizes in pixels).
void ViewerWindow::set_up_scale() {
  float sx = 1, sy = 1;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) glfwGetMonitorContentScale(monitor, &sx, &sy);
  ui_scale_ = options_.content_scale > 0 ? options_.content_scale : std::max(1.0f, sx);
}

void ViewerWindow::close() {
  if (!window_) return;
  glDeleteTextures(1, &texture_);
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  window_ = nullptr;
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The CPU time of the calling thread: what a frame costs the window, whatever the load.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int ViewerWindow::run() {
  if (!open()) {
    std::cerr << "fb76: cannot open a window on this display\n";
    return 1;
  }
  if (orbit_) orbit_->start(now_seconds());  // the first camera, once there is a window to show it
  while (!glfwWindowShouldClose(window_) && !close_) {
    watch_inputs();
    take_orbit_picture();
    const RunControl::Snapshot s = machine();
    print_end(s);
    // A scripted screenshot or keys draw every frame until done (the window closes then).
    const bool scripted = options_.when != ScreenshotWhen::never || keys_done_ < options_.keys.size();
    if (redraw_ > 0 || drawn_ != key_of(s) || screenshot_pending_ || scripted) {
      redraw_ = std::max(0, redraw_ - 1);
      frame(s);
    }
    if (!close_) wait_for_events(s);
  }
  close();
  return status_;
}

FrameKey ViewerWindow::key_of(const RunControl::Snapshot& s) const {
  return {s.state, s.halted, s.writes, s.stop.sequence, s.band, s.patch, orbit_ ? orbit_->shown_number() : 0};
}

// Idle when nothing changes: block until an event (input, the window, a halt or the end of the
// render, which post one); poll at the display rate only while the render can write, and at
// kInputPollSeconds while the scene's files are watched for a reload.
void ViewerWindow::wait_for_events(const RunControl::Snapshot& s) {
  const bool scripted = options_.when != ScreenshotWhen::never || keys_done_ < options_.keys.size();
  const bool writing = control_ && (s.state == RunState::running || (s.state == RunState::paused && !s.halted));
  if (redraw_ > 0 || scripted || writing) {
    glfwWaitEventsTimeout(kFrameSeconds);
  } else if (live_) {
    glfwWaitEventsTimeout(kInputPollSeconds);
  } else {
    glfwWaitEvents();
  }
}

void ViewerWindow::watch_inputs() {
  if (!live_) return;
  const double now = now_seconds();
  if (now - inputs_seen_at_ < kInputPollSeconds) return;
  inputs_seen_at_ = now;
  if (live_->inputs_changed()) reload();
}

void ViewerWindow::reload() {
  if (!live_) return;
  redraw_ = kFramesAfterInput;
  reloaded_at_frame_ = frames_;
  if (!live_->reload()) {
    std::cerr << "fb76: the scene does not read, the window keeps the last picture: " << live_->error() << std::endl;
    return;
  }
  std::cout << "fb76: reloaded " << live_->scene_path().string() << std::endl;
  info_.contents = MemoryContents::planes;
  info_.band = 0;
  info_.depth = live_->depth();
  if (!view_chosen_) view_ = View::intensity;
  printed_end_ = false;
}

double ViewerWindow::fb_ratio() const {
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  return ww > 0 ? static_cast<double>(fw) / ww : 1;
}

WindowMetrics ViewerWindow::metrics() const {
  WindowMetrics m{};
  glfwGetWindowSize(window_, &m.window_width, &m.window_height);
  glfwGetFramebufferSize(window_, &m.fb_width, &m.fb_height);
  m.panel_width = panel_ ? static_cast<int>(std::lround(kPanelWidth * ui_scale_ * fb_ratio())) : 0;
  m.panel_left = panel_left_;
  return m;
}

Placement ViewerWindow::placement() const {
  return place_image(metrics(), last_image_.width, last_image_.height, zoom_, pan_x_, pan_y_);
}

bool ViewerWindow::scripted_shot_due(const RunControl::Snapshot& s) const {
  // The panel and overlays take a couple of frames to lay themselves out.
  constexpr int kSettleFrames = 3;
  if (options_.when != ScreenshotWhen::never && frames_ + 1 < kSettleFrames) return false;
  if (keys_done_ < options_.keys.size()) return false;
  if (live_ && live_->reloads() < options_.after_reloads) return false;
  if (frames_ < reloaded_at_frame_ + kSettleFrames) return false;  // the error's window lays itself out
  switch (options_.when) {
    case ScreenshotWhen::never: return false;
    case ScreenshotWhen::after_frames: return frames_ + 1 >= options_.after_frames;
    case ScreenshotWhen::when_done:
      if (orbit_) return orbit_->last_picture_taken();
      return s.state == RunState::finished || s.state == RunState::stopped || s.state == RunState::failed;
    case ScreenshotWhen::when_paused: return s.state == RunState::paused && s.halted;
  }
  return false;
}

RunControl::Snapshot ViewerWindow::machine() const {
  if (control_) return control_->snapshot();
  RunControl::Snapshot s;
  s.state = RunState::finished;  // a memory image: nothing runs
  return s;
}

// The picture shown: the view of the memory, or of the reference, or the difference.
void ViewerWindow::shown_picture() {
  if (!comparing()) {
    last_image_ = map_view(memory_, info_.layout, view_, settings_);
    values_ = view_values(memory_, info_.layout, view_);
    return;
  }
  const ValuePlane reference = reference_bytes(*info_.reference, info_.layout, view_, info_.band);
  values_ = compare_ == Compare::reference
                ? reference
                : difference(memory_bytes(view_values(memory_, info_.layout, view_), view_), reference);
  last_image_ = picture_of(values_);
}

// `s` is read before the memory: when it says paused or finished, the words cannot change while
// this frame maps them, so a screenshot equals the memory at that moment.
void ViewerWindow::frame(const RunControl::Snapshot& s) {
  const double began = now_seconds(), began_cpu = thread_cpu_seconds();
  drawn_ = key_of(s);
  const bool scripted_shot = scripted_shot_due(s);
  if (info_.live && s.state == RunState::finished) {
    info_.contents = MemoryContents::display;
    if (!view_chosen_) view_ = View::display;
  }
  if (info_.live && s.band >= 0) info_.band = s.band;

  follow_drag();
  scripted_deposits(s);
  shown_picture();
  if (zoom_ == 0) zoom_ = options_.zoom > 0 ? options_.zoom : zoom_to_fit(metrics(), last_image_.width, last_image_.height);
  upload(last_image_);
  const Placement p = placement();
  const std::optional<Inspection> looked = inspection(p);

  ImGui_ImplOpenGL2_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_image(p);
  draw_labels(p);
  const bool rendering = s.state == RunState::running || s.state == RunState::paused;
  if (markers_ && info_.live && rendering) draw_markers(p, s);
  draw_pinned_and_selection(p);
  if (panel_) draw_panel(s, looked);
  draw_memory_window(s, looked);
  draw_reload_error();
  if (help_) draw_help();
  ImGui::Render();
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());

  // Read back before the swap: after it, GL_FRONT reads as zeros under Xvfb (docs/viewer.md).
  if (screenshot_pending_) {
    save_screenshot(*screenshot_pending_);
    screenshot_pending_.reset();
  }
  print_new_stop(s);
  if (scripted_shot) {
    if (!save_screenshot(options_.screenshot)) status_ = 1;
    finish_scripted_shot(looked);
  }
  glfwSwapBuffers(window_);
  orbit_drawn(began, began_cpu);
  ++frames_;
  if (options_.print_frames) std::cout << "frame " << frames_ << std::endl;
  scripted_keys();
}

// The --keys, one a frame once the window has laid itself out, as if typed.
void ViewerWindow::scripted_keys() {
  if (frames_ < 3 || keys_done_ >= options_.keys.size()) return;
  on_key(options_.keys[keys_done_++]);
  redraw_ = kFramesAfterInput;
}

void ViewerWindow::finish_scripted_shot(const std::optional<Inspection>& looked) {
  if (!options_.dump.empty()) {
    save_memory_image(memory_, options_.dump);
    save_dump_description({layout_name(info_.layout), info_.contents, info_.band, info_.depth}, options_.dump,
                          "fb76 view --dump");
  }
  if (options_.print_inspection) {
    if (looked) {
      for (const std::string& line : inspection_lines(*looked)) std::cout << "inspect: " << line << '\n';
    } else {
      std::cout << "inspect: nothing under the cursor\n";
    }
  }
  if (options_.print_statistics)
    for (const std::string& line : statistics_lines()) std::cout << "statistics: " << line << '\n';
  close_ = true;
}

void ViewerWindow::upload(const ViewImage& image) {
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (image.width != texture_width_ || image.height != texture_height_) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    texture_width_ = image.width;
    texture_height_ = image.height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  }
}

void ViewerWindow::draw_image(const Placement& p) {
  const WindowMetrics m = metrics();
  glViewport(0, 0, m.fb_width, m.fb_height);
  glClearColor(0.12f, 0.12f, 0.13f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, m.fb_width, m.fb_height, 0, -1, 1);  // device pixels, origin top-left
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);  // texels exactly, no modulation
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0), glVertex2i(p.x0, p.y0);
  glTexCoord2f(1, 0), glVertex2i(p.x0 + p.width, p.y0);
  glTexCoord2f(1, 1), glVertex2i(p.x0 + p.width, p.y0 + p.height);
  glTexCoord2f(0, 1), glVertex2i(p.x0, p.y0 + p.height);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

// At zoom 16 and more, each visible pixel's value in the dot font, black on bright pixels and
// white on dark ones, in whole device pixels (drawn with GL: a screenful is many thousand dots).
void ViewerWindow::draw_labels(const Placement& p) {
  if (!labels_ || p.zoom < kLabelZoom || values_.width != last_image_.width) return;
  const WindowMetrics m = metrics();
  const int cell = static_cast<int>(p.zoom);
  const int x_first = std::max(0, (canvas_left(m) - p.x0) / cell), y_first = std::max(0, -p.y0 / cell);
  const int x_last = std::min(last_image_.width - 1, (canvas_left(m) + canvas_width(m) - p.x0) / cell);
  const int y_last = std::min(last_image_.height - 1, (m.fb_height - p.y0) / cell);
  glBegin(GL_QUADS);
  for (int y = y_first; y <= y_last; ++y)
    for (int x = x_first; x <= x_last; ++x) {
      const std::size_t k = 4 * (static_cast<std::size_t>(y) * last_image_.width + x);
      const int luma = (2 * last_image_.rgba[k] + 5 * last_image_.rgba[k + 1] + last_image_.rgba[k + 2]) / 8;
      const float ink = luma >= 128 ? 0.0f : 1.0f;
      glColor3f(ink, ink, ink);
      const int cx = p.x0 + x * cell, cy = p.y0 + y * cell;
      for (const LabelDot& d : label_dots(value_text(values_.at(x, y), values_, base_), cell)) {
        glVertex2i(cx + d.x, cy + d.y), glVertex2i(cx + d.x + d.size, cy + d.y);
        glVertex2i(cx + d.x + d.size, cy + d.y + d.size), glVertex2i(cx + d.x, cy + d.y + d.size);
      }
    }
  glEnd();
  glColor3f(1, 1, 1);
}

// A picture corner (in picture pixels) in ImGui's screen coordinates.
ImVec2 ViewerWindow::to_screen(const Placement& p, double x, double y) const {
  const double r = 1 / fb_ratio();
  return ImVec2(static_cast<float>((p.x0 + x * p.zoom) * r), static_cast<float>((p.y0 + y * p.zoom) * r));
}

// The picture pixel a word write at `address` lands on in the current view, if any.
std::optional<ImagePixel> ViewerWindow::write_pixel(ByteAddress address) const {
  const auto p = view_pixel_of(info_.layout, view_, address);
  if (!p) return std::nullopt;
  return ImagePixel{p->x, p->y};
}

void ViewerWindow::draw_markers(const Placement& p, const RunControl::Snapshot& s) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();  // under the panel and the memory window
  // The band being rendered: its rows in the display picture; the whole picture of a plane.
  if (s.band >= 0) {
    const double y0 = view_ == View::display ? info_.layout.band_first_line(s.band) : 0;
    const double lines = view_ == View::display || view_ == View::depth || view_ == View::intensity
                             ? info_.layout.band_lines() : last_image_.height;
    draw->AddRect(to_screen(p, 0, y0), to_screen(p, last_image_.width, y0 + lines), IM_COL32(80, 200, 255, 255), 0, 0, 2);
    char label[64];
    std::snprintf(label, sizeof label, "band %d", s.band);
    const ImVec2 at = to_screen(p, 0, y0);
    draw->AddText(ImVec2(at.x + 4, at.y + 2), IM_COL32(80, 200, 255, 255), label);
  }
  // The last writes, newest brightest.
  for (std::size_t k = 0; k < s.recent_count; ++k) {
    const auto at = write_pixel(s.recent[k]);
    if (!at) continue;
    const auto alpha = static_cast<int>(255 - 200 * k / RunControl::kRecentWrites);
    draw->AddRect(to_screen(p, at->x - 1, at->y - 1), to_screen(p, at->x + 2, at->y + 2), IM_COL32(255, 60, 40, alpha));
  }
}

// The pinned pixel's mark (a yellow square around it) and the dragged rectangle (green).
void ViewerWindow::draw_pinned_and_selection(const Placement& p) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  if (pinned_) {
    const float grow = p.zoom >= 4 ? 0 : 2;
    const ImVec2 a = to_screen(p, pinned_->x, pinned_->y), b = to_screen(p, pinned_->x + 1, pinned_->y + 1);
    draw->AddRect(ImVec2(a.x - grow - 1, a.y - grow - 1), ImVec2(b.x + grow + 1, b.y + grow + 1), IM_COL32(255, 220, 0, 255));
  }
  if (selection_) {
    const PixelRect& r = *selection_;
    draw->AddRect(to_screen(p, std::min(r.x0, r.x1), std::min(r.y0, r.y1)),
                  to_screen(p, std::max(r.x0, r.x1) + 1, std::max(r.y0, r.y1) + 1), IM_COL32(60, 255, 120, 255));
  }
}

std::vector<std::string> ViewerWindow::inspection_lines(const Inspection& in) const {
  std::vector<std::string> lines = in.lines();
  if (info_.reference && comparable(view_)) {
    const ValuePlane mem = memory_bytes(view_values(memory_, info_.layout, view_), view_);
    const ValuePlane ref = reference_bytes(*info_.reference, info_.layout, view_, info_.band);
    const int m = mem.at(in.x, in.y), r = ref.at(in.x, in.y);
    lines.push_back("memory: display byte " + std::to_string(m));
    lines.push_back("reference: display byte " + std::to_string(r));
    lines.push_back("difference: " + std::string(m - r > 0 ? "+" : "") + std::to_string(m - r));
  }
  return lines;
}

std::optional<ImagePixel> ViewerWindow::cursor_pixel() const {
  double cx, cy;
  glfwGetCursorPos(window_, &cx, &cy);
  return pixel_under_cursor(metrics(), placement(), cx, cy, last_image_.width, last_image_.height);
}

std::optional<Inspection> ViewerWindow::inspection(const Placement&) const {
  std::optional<ImagePixel> at = pinned_;
  // Over a window of the panel's (the memory window lies over the picture) nothing is inspected.
  if (!at && !ImGui::GetIO().WantCaptureMouse) at = cursor_pixel();
  if (!at) return std::nullopt;
  return inspect(memory_, info_.layout, view_, info_.contents, at->x, at->y, info_.depth);
}

void ViewerWindow::draw_panel(const RunControl::Snapshot& s, const std::optional<Inspection>& looked) {
  int ww, wh;
  glfwGetWindowSize(window_, &ww, &wh);
  const float width = static_cast<float>(kPanelWidth * ui_scale_);
  ImGui::SetNextWindowPos(ImVec2(panel_left_ ? 0 : static_cast<float>(ww) - width, 0));
  ImGui::SetNextWindowSize(ImVec2(width, static_cast<float>(wh)));
  ImGui::Begin("fb76", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushTextWrapPos(0);  // wrap every line at the panel's edge
  draw_view_section();

  ImGui::Separator();
  ImGui::TextUnformatted(orbit_ ? "Orbit (drag: orbit, wheel: dolly)" : "Machine");
  if (orbit_) {
    draw_orbit_section();
  } else if (info_.live && control_) {
    machine_.draw(s, *control_, map());
  } else {
    ImGui::Text("memory image: %s", info_.contents == MemoryContents::display ? "display picture" : "band planes");
    if (info_.contents == MemoryContents::planes) ImGui::Text("band %d", info_.band);
  }

  ImGui::Separator();
  ImGui::TextUnformatted(pinned_ ? "Inspector (pinned: Esc unpins)" : "Inspector");
  if (looked) {
    for (const std::string& line : inspection_lines(*looked)) ImGui::TextWrapped("%s", line.c_str());
  } else {
    ImGui::TextDisabled("move the cursor over the picture");
  }
  ImGui::Separator();
  draw_statistics();
  ImGui::Separator();
  ImGui::TextDisabled("H: help   Tab: panel   D: dock");
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void ViewerWindow::draw_view_section() {
  ImGui::TextUnformatted("View");
  int v = static_cast<int>(view_);
  const char* names[] = {"1 display picture", "2 intensity plane", "3 depth plane", "4 raw words"};
  for (int k = 0; k < 4; ++k)
    if (ImGui::RadioButton(names[k], &v, k)) set_view(static_cast<View>(k));
  if (view_ == View::depth) {
    int black = settings_.depth_black, white = settings_.depth_white;
    if (ImGui::SliderInt("black", &black, 0, 65535)) settings_.depth_black = static_cast<std::uint16_t>(black);
    if (ImGui::SliderInt("white", &white, 0, 65535)) settings_.depth_white = static_cast<std::uint16_t>(white);
    ImGui::Checkbox("false colour (F)", &settings_.false_colour);
    if (ImGui::Button("auto range (A)")) auto_depth_range();
  }
  if (info_.reference) {
    int c = static_cast<int>(compare_);
    ImGui::TextUnformatted("Compare (C)");
    for (int k = 0; k < 3; ++k) {
      if (k == 1) ImGui::SameLine();  // "difference" on a line of its own, so it is never cut off
      if (ImGui::RadioButton(compare_name(static_cast<Compare>(k)), &c, k)) compare_ = static_cast<Compare>(k);
    }
    if (!comparable(view_)) ImGui::TextDisabled("views 1 and 2 compare with the reference");
    if (comparing() && compare_ == Compare::difference) {
      // The colour scale: -255 .. 0 .. +255 display bytes.
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
      ImDrawList* draw = ImGui::GetWindowDrawList();
      for (int k = 0; k < 64; ++k) {
        const Rgb col = difference_colour(-255 + k * 510 / 63);
        const float left = at.x + w * static_cast<float>(k) / 64, right = at.x + w * static_cast<float>(k + 1) / 64;
        draw->AddRectFilled(ImVec2(left, at.y), ImVec2(right, at.y + h), IM_COL32(col.r, col.g, col.b, 255));
      }
      ImGui::Dummy(ImVec2(w, h));
      ImGui::TextUnformatted("-255 (reference brighter)  0  +255");
    }
  }
  ImGui::Text("zoom %s   %s", zoom_name(zoom_).c_str(), info_.layout.describe().c_str());
  ImGui::Text("values in %s (O)%s", base_ == NumberBase::octal ? "octal" : "decimal",
              labels_ ? "" : ", labels off (V)");
}

std::vector<std::string> ViewerWindow::statistics_lines() const {
  const PlaneStatistics st = plane_statistics(values_, selection_);
  std::vector<std::string> lines;
  if (selection_) {
    const PixelRect& r = *selection_;
    lines.push_back("rectangle (" + std::to_string(std::min(r.x0, r.x1)) + ", " + std::to_string(std::min(r.y0, r.y1)) +
                    ") - (" + std::to_string(std::max(r.x0, r.x1)) + ", " + std::to_string(std::max(r.y0, r.y1)) + ")");
  } else {
    lines.push_back(std::string("the whole ") + (comparing() ? compare_name(compare_) : view_name(view_)));
  }
  lines.push_back("pixels " + std::to_string(st.pixels) + ", drawn " + std::to_string(st.drawn) + " (not " +
                  value_text(values_.clear, values_, base_) + ")");
  if (st.drawn) {
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.3f", st.mean);
    lines.push_back("min " + value_text(st.min, values_, base_) + ", max " + value_text(st.max, values_, base_) +
                    ", mean " + mean + " (decimal)");
  }
  return lines;
}

void ViewerWindow::draw_statistics() {
  ImGui::TextUnformatted(selection_ ? "Statistics (right-drag; Esc clears)" : "Statistics (right-drag a rectangle)");
  for (const std::string& line : statistics_lines()) ImGui::TextWrapped("%s", line.c_str());
  const PlaneStatistics st = plane_statistics(values_, selection_);
  float bins[PlaneStatistics::kBins];
  for (int k = 0; k < PlaneStatistics::kBins; ++k) bins[k] = static_cast<float>(st.histogram[static_cast<std::size_t>(k)]);
  ImGui::PlotHistogram("##histogram", bins, PlaneStatistics::kBins, 0, nullptr, 0, FLT_MAX,
                       ImVec2(ImGui::GetContentRegionAvail().x, static_cast<float>(60 * ui_scale_)));
  ImGui::TextDisabled("histogram of the drawn values, %s to %s", value_text(values_.smallest, values_, base_).c_str(),
                      value_text(values_.largest, values_, base_).c_str());
}

// A scene that no longer reads: its error over the picture, which is the last good one.
void ViewerWindow::draw_reload_error() {
  if (!live_ || live_->error().empty()) return;
  const WindowMetrics m = metrics();
  const double r = 1 / fb_ratio();
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(canvas_left(m) * r), 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(canvas_width(m) * r), 0));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(120, 20, 20, 255));
  ImGui::Begin("reload", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing |
                                      ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushTextWrapPos(static_cast<float>(canvas_width(m) * r) - 10);
  ImGui::TextUnformatted("The scene does not read; the picture is the last good one. Save a fix to reload (F5).");
  ImGui::TextUnformatted(live_->error().c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
  ImGui::PopStyleColor();
}

void ViewerWindow::draw_memory_window(const RunControl::Snapshot& s, const std::optional<Inspection>& looked) {
  std::optional<ByteAddress> inspected;
  if (looked) inspected = looked->address;
  memory_window_.draw({memory_, info_.layout, info_.contents, info_.depth, control_ ? &s : nullptr, control_, inspected});
}

// The --deposit words, typed into the memory window as it were, at the first moment it allows.
void ViewerWindow::scripted_deposits(const RunControl::Snapshot& s) {
  const RunControl::Snapshot* machine = control_ ? &s : nullptr;
  if (deposited_ || !may_deposit(machine)) return;
  for (const ViewerOptions::Deposit& d : options_.deposits) memory_window_.deposit(memory_, machine, d.address, d.word);
  deposited_ = true;
}

// Each halt once, as a debugger prints where it stopped.
void ViewerWindow::print_new_stop(const RunControl::Snapshot& s) {
  if (!options_.print_stop || !control_ || !s.halted || s.stop.sequence == printed_stop_) return;
  printed_stop_ = s.stop.sequence;
  std::cout << "stopped: " << describe_stop(s.stop, map()) << std::endl;
}

// The end of a live render, once (and once again after each reload).
void ViewerWindow::print_end(const RunControl::Snapshot& s) {
  if (!live_ || printed_end_ || s.state == RunState::running || s.state == RunState::paused) return;
  printed_end_ = true;
  const char* how = s.state == RunState::finished ? "finished" : s.state == RunState::stopped ? "stopped" : "failed";
  std::cout << "fb76: the render " << how << " after " << s.writes << " word writes" << std::endl;
}

void ViewerWindow::draw_help() {
  ImGui::SetNextWindowPos(ImVec2(20, 20), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::Begin("keys (Esc or H closes)", &help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  if (ImGui::BeginTable("keys", 2)) {
    for (const KeyHelp& k : kViewerKeys) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(k.action);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

bool ViewerWindow::save_screenshot(const std::filesystem::path& path) {
  const WindowMetrics m = metrics();
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(m.fb_width) * m.fb_height * 3);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m.fb_width, m.fb_height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  // GL's rows run bottom to top.
  std::vector<std::uint8_t> top_down(rows.size());
  const std::size_t stride = static_cast<std::size_t>(m.fb_width) * 3;
  for (int y = 0; y < m.fb_height; ++y)
    std::copy_n(rows.data() + (m.fb_height - 1 - y) * stride, stride, top_down.data() + y * stride);
  try {
    export_png8(path, m.fb_width, m.fb_height, 3, top_down);
    std::cout << "fb76: screenshot " << path.string() << '\n';
    return true;
  } catch (const std::exception& e) {
    std::cerr << "fb76: " << e.what() << '\n';
    return false;
  }
}

void ViewerWindow::auto_depth_range() {
  std::uint16_t lo = 0xFFFF, hi = 0;
  const AddressRange& plane = address_map(info_.layout, MemoryContents::planes).range(Region::depth_plane);
  for (WordIndex i = plane.first / 2; i <= plane.last / 2; ++i) {
    const std::uint16_t d = memory_.peek(i);
    if (d == 0xFFFF) continue;
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  if (lo > hi) return;
  settings_.depth_white = lo;  // nearest white
  settings_.depth_black = hi;
}

// Zooms about the cursor when it is over the canvas (the pixel under it stays), else about the
// canvas's centre.
void ViewerWindow::zoom_to(double zoom) {
  if (zoom == zoom_) return;
  const WindowMetrics m = metrics();
  double cx, cy;
  glfwGetCursorPos(window_, &cx, &cy);
  const double dx = cx * m.fb_width / std::max(1, m.window_width);
  const bool over_canvas = dx >= canvas_left(m) && dx < canvas_left(m) + canvas_width(m) && cy >= 0 && cy < m.window_height;
  if (!over_canvas) {
    cx = (canvas_left(m) + canvas_width(m) / 2.0) * m.window_width / std::max(1, m.fb_width);
    cy = m.window_height / 2.0;
  }
  const Pan pan = zoom_about(m, placement(), last_image_.width, last_image_.height, zoom, cx, cy);
  zoom_ = zoom, pan_x_ = pan.x, pan_y_ = pan.y;
}

void ViewerWindow::on_key(int key) {
  const WindowMetrics m = metrics();
  switch (key) {
    case GLFW_KEY_1: set_view(View::display); break;
    case GLFW_KEY_2: set_view(View::intensity); break;
    case GLFW_KEY_3: set_view(View::depth); break;
    case GLFW_KEY_4: set_view(View::raw); break;
    case GLFW_KEY_F: settings_.false_colour = !settings_.false_colour; break;
    case GLFW_KEY_A: auto_depth_range(); break;
    case GLFW_KEY_R: settings_.depth_black = 0xFFFF, settings_.depth_white = 0; break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: zoom_to(zoom_in(zoom_)); break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: zoom_to(zoom_out(zoom_)); break;
    case GLFW_KEY_0: zoom_ = zoom_to_fit(m, last_image_.width, last_image_.height), pan_x_ = pan_y_ = 0; break;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_UP:
    case GLFW_KEY_DOWN: {
      if (!pinned_) pinned_ = ImagePixel{last_image_.width / 2, last_image_.height / 2};
      pinned_->x += key == GLFW_KEY_LEFT ? -1 : key == GLFW_KEY_RIGHT ? 1 : 0;
      pinned_->y += key == GLFW_KEY_UP ? -1 : key == GLFW_KEY_DOWN ? 1 : 0;
      pinned_->x = std::clamp(pinned_->x, 0, last_image_.width - 1);
      pinned_->y = std::clamp(pinned_->y, 0, last_image_.height - 1);
      break;
    }
    case GLFW_KEY_ESCAPE:  // the innermost thing first: the help, the pin, the rectangle, then the window
      if (help_) {
        help_ = false;
      } else if (pinned_) {
        pinned_.reset();
      } else if (selection_) {
        selection_.reset();
      } else {
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
      break;
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window_, GLFW_TRUE); break;
    case GLFW_KEY_SPACE: if (control_) control_->toggle_pause(); break;
    case GLFW_KEY_N: if (control_) control_->step_patch(); break;
    case GLFW_KEY_S: if (control_) control_->step_writes(static_cast<std::uint64_t>(machine_.step_writes())); break;
    case GLFW_KEY_T:
      if (control_ && control_->snapshot().emulated_seconds) control_->set_pace_1976(next_pace_1976(control_->snapshot().pace_1976));
      break;
    case GLFW_KEY_E: memory_window_.toggle(); break;
    case GLFW_KEY_G: memory_window_.focus_go_to(); break;
    case GLFW_KEY_I: memory_window_.toggle_follow(); break;
    // The memory window's keys act on what it shows, so only while it is shown.
    case GLFW_KEY_W:
      if (control_ && memory_window_.shown()) memory_window_.toggle_watch(*control_, control_->snapshot());
      break;
    case GLFW_KEY_PAGE_UP:
    case GLFW_KEY_PAGE_DOWN:
      if (memory_window_.shown())
        memory_window_.scroll(key == GLFW_KEY_PAGE_UP ? -MemoryWindow::kRows : MemoryWindow::kRows, memory_.size_bytes());
      break;
    case GLFW_KEY_LEFT_BRACKET:
    case GLFW_KEY_RIGHT_BRACKET:
      if (control_) {
        const double rate = control_->snapshot().writes_per_second;
        const double base = rate > 0 ? rate : 1e6;  // from unlimited, start at a million a second
        control_->set_writes_per_second(key == GLFW_KEY_LEFT_BRACKET ? base / 2 : (rate > 0 ? base * 2 : base));
      }
      break;
    case GLFW_KEY_U: if (control_) control_->set_writes_per_second(0); break;
    case GLFW_KEY_M: markers_ = !markers_; break;
    case GLFW_KEY_O: base_ = base_ == NumberBase::octal ? NumberBase::decimal : NumberBase::octal; break;
    case GLFW_KEY_V: labels_ = !labels_; break;
    case GLFW_KEY_C:
      if (info_.reference) compare_ = static_cast<Compare>((static_cast<int>(compare_) + 1) % 3);
      break;
    case GLFW_KEY_D: panel_left_ = !panel_left_; break;
    case GLFW_KEY_F5:
    case GLFW_KEY_L: reload(); break;
    case GLFW_KEY_P: {
      std::filesystem::path path;
      do path = "fb76-screenshot-" + std::to_string(++screenshot_number_) + ".png";
      while (std::filesystem::exists(path));
      screenshot_pending_ = path;  // read back from the next frame, before its swap
      break;
    }
    case GLFW_KEY_TAB: panel_ = !panel_; break;
    case GLFW_KEY_H:
    case GLFW_KEY_F1: help_ = !help_; break;
    default: break;
  }
}

// Left: drag to pan, click to pin. Right (or Shift with the left): drag a rectangle for the
// statistics; a right click without a drag clears it.
void ViewerWindow::on_mouse_button(int button, int action, int mods) {
  const bool select = button == GLFW_MOUSE_BUTTON_RIGHT || (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT));
  // A rectangle ends with its button's release, whether Shift is still held or not.
  if (select || (action == GLFW_RELEASE && selecting_)) {
    const auto at = cursor_pixel();
    if (action == GLFW_PRESS) {
      selecting_ = at.has_value(), dragged_ = false;
      if (at) select_from_ = *at;
    } else if (selecting_) {
      selecting_ = false;
      if (at && (at->x != select_from_.x || at->y != select_from_.y)) {
        selection_ = PixelRect{select_from_.x, select_from_.y, at->x, at->y};
      } else if (!dragged_) {
        selection_.reset();
      }
    }
    return;
  }
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  double x, y;
  glfwGetCursorPos(window_, &x, &y);
  if (action == GLFW_PRESS) {
    dragging_ = true, dragged_ = false, drag_x_ = x, drag_y_ = y;
    return;
  }
  if (!dragging_) return;
  dragging_ = false;
  if (dragged_) return;
  // A click without a drag pins the inspector to the pixel under the cursor.
  pinned_ = cursor_pixel();
}

// Panning follows the cursor while the left button is held; a move of a few pixels makes the
// press a drag rather than a click. A rectangle being dragged follows the cursor.
void ViewerWindow::follow_drag() {
  if (selecting_) {
    if (const auto at = cursor_pixel(); at && (at->x != select_from_.x || at->y != select_from_.y)) {
      selection_ = PixelRect{select_from_.x, select_from_.y, at->x, at->y};
      dragged_ = true;
    }
    return;
  }
  if (!dragging_) return;
  double x, y;
  glfwGetCursorPos(window_, &x, &y);
  if (!dragged_ && std::abs(x - drag_x_) + std::abs(y - drag_y_) < 3) return;
  dragged_ = true;
  if (orbit_) {  // the orbit turns the camera instead of panning
    orbit_->drag(x - drag_x_, y - drag_y_);
    drag_x_ = x, drag_y_ = y;
    return;
  }
  const double scale = fb_ratio();
  pan_x_ += static_cast<int>(std::lround((x - drag_x_) * scale));
  pan_y_ += static_cast<int>(std::lround((y - drag_y_) * scale));
  drag_x_ = x, drag_y_ = y;
}

// The wheel zooms; in the orbit it dollies the camera (+ and - still zoom).
void ViewerWindow::on_scroll(double dy) {
  if (orbit_) return orbit_->dolly(dy);
  zoom_to(dy > 0 ? zoom_in(zoom_) : zoom_out(zoom_));
}

// A newer finished picture of the orbit into the memory shown (the next frame draws it).
// A scripted orbit ends with status 1 when a picture fails to render or to be written.
void ViewerWindow::take_orbit_picture() {
  if (!orbit_) return;
  try {
    orbit_->take_picture(now_seconds());
  } catch (const std::exception& e) {
    std::cerr << "fb76: " << e.what() << std::endl;
    status_ = 1, close_ = true;
  }
  if (const std::string e = orbit_->render().error(); orbit_->scripted() && !e.empty()) {
    std::cerr << "fb76: the orbit's render failed: " << e << std::endl;
    status_ = 1, close_ = true;
  }
}

// After a frame's swap: a scripted orbit whose last picture is now on the screen is over.
void ViewerWindow::orbit_drawn(double frame_began, double frame_began_cpu) {
  if (!orbit_) return;
  const double now = now_seconds();
  orbit_->drawn(now, now - frame_began, thread_cpu_seconds() - frame_began_cpu);
  if (orbit_->finished()) close_ = true;
}

void ViewerWindow::draw_orbit_section() {
  for (const std::string& line : orbit_->panel_lines(now_seconds())) ImGui::TextWrapped("%s", line.c_str());
}

}  // namespace

int run_viewer(Memory& memory, MemoryInfo info, RunControl* control, LiveRender* live, const ViewerOptions& options,
               OrbitSession* orbit) {
  glfwSetErrorCallback([](int code, const char* text) {
    std::cerr << "fb76: GLFW error 0x" << std::hex << code << std::dec << ": " << text << '\n';
  });
  if (!glfwInit()) {
    std::cerr << "fb76: no display: set DISPLAY, or use fb76 render\n";
    return 2;
  }
  // A halt or the end of the render wakes the window from its wait for events.
  if (control) control->set_on_halt([] { glfwPostEmptyEvent(); });
  if (orbit) orbit->render().set_on_picture([] { glfwPostEmptyEvent(); });  // a finished picture
  int status;
  {
    ViewerWindow window(memory, std::move(info), control, live, options, orbit);
    status = window.run();
  }
  if (orbit) orbit->render().set_on_picture(nullptr);
  if (control) control->set_on_halt(nullptr);
  glfwTerminate();
  return status;
}

}  // namespace fb76
