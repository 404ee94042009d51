// The map from the screen back to the world that a scanned piece's Newton lanes apply at their
// solutions (renderer/newton_lanes.hpp), made from the projection by WorldFrames
// (renderer/world_frame.hpp) and handed to the subdivision with its depth clip
// (renderer/subdivision.hpp). Plain data: it crosses into the SIMD builds.
#pragma once

namespace fb76 {

// The world from the screen, p = M^-1 ((X, Y, E) - a) (renderer/world_frame.hpp), and its
// tests' bounds: where a scanned piece's lanes have it, each lane maps its surface point and
// tangents to the world's point and unit normal, as WorldFrames::at does, operation for
// operation.
struct WorldMapIn {
  double m[3][3];  // M^-1, column-major: m[column][row]
  double offset[3];  // a
  double tangent_floor, degenerate;  // WorldFrames::kTangentFloor, kDegenerate
};

}  // namespace fb76
