#include "renderer/world_frame.hpp"

#include <cmath>

namespace fb76 {

WorldFrames::WorldFrames(const ScreenProjection& projection) {
  const Mat4& m = projection.screen_from_world();  // column-major: m[column][row]
  glm::mat<3, 3, Real> xye;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) xye[c][r] = m[c][r];
  world_from_screen_ = glm::inverse(xye);
  offset_ = Vec3(m[3][0], m[3][1], m[3][2]);
}

WorldFrames::WorldFrames(const WorldMapIn& map) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) world_from_screen_[c][r] = map.m[c][r];
  offset_ = Vec3(map.offset[0], map.offset[1], map.offset[2]);
  tangent_floor_ = map.tangent_floor, degenerate_ = map.degenerate;
}

WorldMapIn WorldFrames::lanes_map() const {
  WorldMapIn w;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) w.m[c][r] = world_from_screen_[c][r];
  for (int r = 0; r < 3; ++r) w.offset[r] = offset_[r];
  w.tangent_floor = tangent_floor_, w.degenerate = degenerate_;
  return w;
}

FrameEnd WorldFrames::at(const ScreenFrame& f, BezierPatch::Frame& out) const {
  // A tangent short against the point itself is mostly rounding: the net's numbers are of the
  // point's size, and along a collapsed edge (the knob's apex, the bottom's centre) a slope of
  // zero comes out of its sums as their rounding. frame() would step towards the patch's centre.
  const Real floor = tangent_floor_ * tangent_floor_ * glm::dot(f.point, f.point);
  if (!(glm::dot(f.along_s, f.along_s) > floor && glm::dot(f.along_t, f.along_t) > floor)) return FrameEnd::short_tangent;
  const Vec3 du = world_from_screen_ * f.along_s, dv = world_from_screen_ * f.along_t;
  // BezierPatch::frame's normal and its test of a degenerate point, on squared lengths: one
  // square root and one division rather than three of each (the numbers differ from frame()'s
  // by their rounding anyway).
  const Vec3 n = glm::cross(dv, du);
  const Real len2 = glm::dot(n, n);
  if (!(len2 > degenerate_ * (glm::dot(du, du) * glm::dot(dv, dv)) && len2 > 0)) return FrameEnd::degenerate;
  out.position = world_from_screen_ * (f.point - offset_);
  out.normal = n * (1 / std::sqrt(len2));
  return FrameEnd::given;
}

}  // namespace fb76
