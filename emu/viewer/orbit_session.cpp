#include "emu/viewer/orbit_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "emu/clock.hpp"
#include "framebuffer/picture_export.hpp"

namespace fb76 {

namespace {

std::string printed(const char* format, double x) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace

OrbitSession::OrbitSession(OrbitRender& render, Memory& shown, const OrbitPose& start, OrbitScript script,
                           std::ostream& log)
    : render_(render), shown_memory_(shown), start_(render.orbit().clamped(start)), pose_(start_),
      script_(std::move(script)), log_(log) {}

void OrbitSession::start(double now) {
  started_at_ = now;
  ask(pose_);
}

void OrbitSession::ask(const OrbitPose& pose) {
  pose_ = render_.orbit().clamped(pose);
  render_.request(pose_);
}

// Step k of a scripted orbit: the start moved k steps (computed from k, not summed, so that
// each step's pose is the same numbers however it is reached).
OrbitPose OrbitSession::step_pose(int step) const {
  OrbitPose p = start_;
  p.azimuth_degrees += step * script_.step_azimuth;
  p.elevation_degrees += step * script_.step_elevation;
  return render_.orbit().clamped(p);
}

void OrbitSession::drag(double dx, double dy) {
  if (scripted() || (dx == 0 && dy == 0)) return;  // a scripted orbit is not steered
  OrbitPose p = pose_;
  p.azimuth_degrees -= dx * kDegreesPerPixel;
  p.elevation_degrees += dy * kDegreesPerPixel;
  ask(p);
}

void OrbitSession::dolly(double notches) {
  if (scripted() || notches == 0) return;
  OrbitPose p = pose_;
  p.distance *= std::pow(kDollyPerNotch, notches);
  ask(p);
}

bool OrbitSession::take_picture(double now) {
  const std::shared_ptr<const OrbitPicture> latest = render_.latest();
  if (!latest || (shown_ && latest->number == shown_->number)) return false;
  for (WordIndex i = 0; i < shown_memory_.size_words(); ++i) shown_memory_.poke(i, latest->words[i]);
  shown_ = latest;
  rate_.shown(now);
  const int step = taken_++;
  if (!scripted()) return true;
  emulated_total_ += latest->emulated_seconds;
  host_total_ += latest->host_seconds;
  if (taken_ < script_.steps) ask(step_pose(taken_));  // the next one renders while this is drawn
  log_ << "orbit " << step << ": --orbit-pose " << orbit_pose_text(latest->pose);
  if (!script_.out.empty()) write_picture(*latest, step);
  log_ << std::endl;
  return true;
}

void OrbitSession::write_picture(const OrbitPicture& picture, int step) {
  char name[32];
  std::snprintf(name, sizeof name, "orbit-%04d.png", step);
  const std::filesystem::path path = script_.out / name;
  export_picture(picture.film, picture.depth, path);  // a temporary renamed (framebuffer/output_file.hpp)
  log_ << " " << path.string();
}

void OrbitSession::drawn(double now, double frame_seconds, double frame_cpu_seconds) {
  frame_seconds_ = frame_seconds, frame_cpu_seconds_ = frame_cpu_seconds;
  frame_total_ += frame_seconds, frame_cpu_total_ += frame_cpu_seconds, ++frames_;
  if (!last_picture_taken() || finished_) return;
  finished_ = true;
  print_rate(now);
}

void OrbitSession::print_rate(double now) {
  const double seconds = now - started_at_;
  measured_rate_ = seconds > 0 ? script_.steps / seconds : 0;
  log_ << "fb76: orbit: " << script_.steps << " pictures in " << printed("%.3f", seconds) << " s: "
       << printed("%.2f", *measured_rate_) << " pictures per second, the window's drawing included (the job "
       << printed("%.1f", 1000 * host_total_ / script_.steps) << " ms a picture on the host; the 1976 machine "
       << format_duration(emulated_total_ / script_.steps) << " a picture; the window "
       << printed("%.1f", 1000 * frame_total_ / std::max(1, frames_)) << " ms a frame, "
       << printed("%.1f", 1000 * frame_cpu_total_ / std::max(1, frames_)) << " ms of it on a CPU, " << frames_ << " frames)"
       << std::endl;
}

std::vector<std::string> OrbitSession::panel_lines(double now) const {
  std::vector<std::string> lines;
  const Orbit& orbit = render_.orbit();
  lines.push_back("azimuth " + printed("%.1f", pose_.azimuth_degrees) + " deg, elevation " +
                  printed("%.1f", orbit.start_elevation_degrees() + pose_.elevation_degrees) + " deg");
  lines.push_back("distance x" + printed("%.3f", pose_.distance) + " of the scene's (" +
                  printed("%.3f", orbit.min_distance()) + " to " + printed("%.0f", orbit.max_distance()) + ")");
  const std::optional<double> rate = rate_.per_second();
  // Over the last pictures shown: when the camera rests, the rate of the last moves stays.
  if (!rate) {
    lines.push_back("pictures per second: not yet two pictures");
  } else {
    lines.push_back("pictures per second " + printed("%.2f", *rate) + " (over " + printed("%.1f", rate_.span()) + " s" +
                    (now - rate_.last() > PictureRate::kWindowSeconds ? ", before the camera rested)" : ")"));
  }
  if (shown_) {
    lines.push_back("1976 time per picture " + format_duration(shown_->emulated_seconds));
    lines.push_back("host time of the job " + printed("%.1f", 1000 * shown_->host_seconds) + " ms, of the window's frame " +
                    printed("%.1f", 1000 * frame_seconds_) + " ms (" + printed("%.1f", 1000 * frame_cpu_seconds_) +
                    " ms CPU)");
  }
  lines.push_back("pictures " + std::to_string(shown_number()) + ", stopped for a newer camera " +
                  std::to_string(render_.superseded()));
  if (scripted()) lines.push_back("scripted: picture " + std::to_string(taken_) + " of " + std::to_string(script_.steps));
  lines.push_back(render_.rendering() ? "rendering the newest camera"
                  : scripted()        ? "idle"
                                      : "idle: drag to orbit, scroll to dolly");
  if (const std::string e = render_.error(); !e.empty()) lines.push_back("the render failed: " + e);
  return lines;
}

}  // namespace fb76
