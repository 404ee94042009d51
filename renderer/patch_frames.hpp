// Four frames of one Bezier patch at once (BezierPatch::frames, renderer/bezier_patch.hpp): the
// points and unit normals of a reflecting fragment's four corners, in SIMD lanes. Each lane does
// BezierPatch::evaluate's and BezierPatch::frame's operations in their order, so a frame is
// theirs bit for bit; a lane whose normal is too short to divide by (a degenerate point, where
// frame() steps towards the patch's centre) is marked, and the caller takes frame() there.
//
// Compiled twice from renderer/patch_frames.cpp, as renderer/newton_lanes.cpp is at its first two
// widths (see there): two lanes for any x86-64, four with AVX2 (and no FMA). Only plain data
// crosses this interface.
#pragma once

namespace fb76 {

struct PatchFramesIn {
  double net[3][16];  // the control net a coordinate at a time: net[c][4 i + j] is P[4i + j]'s
  double u[4], v[4];  // the four parameter points
};

struct PatchFramesOut {
  double position[3][4], normal[3][4];  // [coordinate][point]
  bool degenerate[4];                   // frame() would step away from the point: take it there
};

// With the widest build the processor can run.
void patch_frames(const PatchFramesIn& in, PatchFramesOut& out);

// Each build by itself, for the tests (the four lanes only where avx2_lanes_available(),
// renderer/lane_builds.hpp).
void patch_frames_2(const PatchFramesIn& in, PatchFramesOut& out);
void patch_frames_4(const PatchFramesIn& in, PatchFramesOut& out);

}  // namespace fb76
