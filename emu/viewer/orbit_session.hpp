// The window's side of the orbit (`fb76 view SCENE --orbit`): the pose that the mouse moves
// (a left drag orbits, the wheel dollies), the finished pictures taken into the memory the
// window shows, their rate, and the scripted orbit (--orbit-steps): a fixed step after each
// finished picture, each picture optionally written out, the rate printed at the end.
// No window library: the window calls it with the mouse's moves and the frames it draws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "emu/viewer/orbit_render.hpp"
#include "emu/viewer/picture_rate.hpp"
#include "framebuffer/memory.hpp"

namespace fb76 {

struct OrbitScript {
  int steps = 0;                  // 0: the interactive orbit; else this many pictures, then close
  Real step_azimuth = 10;         // degrees added after each finished picture
  Real step_elevation = 0;
  std::filesystem::path out;      // each picture written here as orbit-NNNN.png (empty: none)
};

class OrbitSession {
 public:
  static constexpr Real kDegreesPerPixel = 0.4;  // of a drag, in screen coordinates
  static constexpr Real kDollyPerNotch = 0.9;    // the distance times this for each wheel notch in

  // `shown`: the memory the window maps, which holds the last finished picture. `log`: where
  // each step of a scripted orbit and its rate are printed.
  OrbitSession(OrbitRender& render, Memory& shown, const OrbitPose& start, OrbitScript script, std::ostream& log);

  OrbitRender& render() { return render_; }
  const OrbitPose& pose() const { return pose_; }
  bool scripted() const { return script_.steps > 0; }

  // Asks for the first picture (`now`: seconds of a steady clock, as for the others).
  void start(double now);
  // A drag by (dx, dy) screen coordinates: right turns the camera left about the look-at point,
  // down raises it.
  void drag(double dx, double dy);
  // Wheel notches: in (> 0) brings the camera nearer.
  void dolly(double notches);

  // Takes a newer finished picture into the shown memory, if there is one (and, scripted, asks
  // for the next step and writes the picture). True when it did.
  bool take_picture(double now);
  // The window has drawn a frame with the shown picture, ending at `now`, in `frame_seconds`
  // (wall time) of which `frame_cpu_seconds` on a CPU.
  void drawn(double now, double frame_seconds, double frame_cpu_seconds = 0);
  std::uint64_t shown_number() const { return shown_ ? shown_->number : 0; }
  // A scripted orbit whose last picture is in the shown memory (the frame drawing it is next).
  bool last_picture_taken() const { return scripted() && taken_ >= script_.steps; }
  // ... and drawn: the orbit is over, the rate printed.
  bool finished() const { return finished_; }
  // The rate measured by a finished scripted orbit: pictures a second, the window's drawing in.
  std::optional<double> measured_rate() const { return measured_rate_; }

  // What the panel says.
  std::vector<std::string> panel_lines(double now) const;

 private:
  void ask(const OrbitPose& pose);
  OrbitPose step_pose(int step) const;
  void write_picture(const OrbitPicture& picture, int step);
  void print_rate(double now);

  OrbitRender& render_;
  Memory& shown_memory_;
  OrbitPose start_, pose_;
  OrbitScript script_;
  std::ostream& log_;
  std::shared_ptr<const OrbitPicture> shown_;
  PictureRate rate_;
  double started_at_ = 0;
  int taken_ = 0;               // pictures taken into the shown memory
  double emulated_total_ = 0;   // of the scripted pictures, for their mean
  double host_total_ = 0;
  double frame_seconds_ = 0;    // the window's last frame
  double frame_cpu_seconds_ = 0;
  double frame_total_ = 0, frame_cpu_total_ = 0;  // of the frames drawn
  int frames_ = 0;
  bool finished_ = false;
  std::optional<double> measured_rate_;
};

}  // namespace fb76
