// The viewer's orbit (docs/viewer.md): the scene's camera carried about its look-at point by an
// azimuth about the camera's up vector, an elevation towards it, and a dolly along the line of
// sight. A pose is relative to the scene's camera, so the zero pose is that camera bit for bit,
// and `fb76 render --orbit-pose` makes the same camera as the viewer from the same numbers.
#pragma once

#include <optional>
#include <string>

#include "renderer/camera.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

struct OrbitPose {
  Real azimuth_degrees = 0;    // about the up vector, counter-clockwise seen from above
  Real elevation_degrees = 0;  // towards the up vector
  Real distance = 1;           // a multiple of the scene's eye-to-look-at distance
  bool operator==(const OrbitPose&) const = default;
};

// Where the orbit may go for one scene's camera, and the cameras it gives.
class Orbit {
 public:
  // The elevation stays this far short of the poles, where the up vector gives no picture.
  static constexpr Real kPoleMarginDegrees = 5;

  explicit Orbit(const Scene& scene);

  // The pose moved back inside the limits: the elevation short of the poles, the distance
  // between min_distance() and max_distance(); the azimuth as given.
  OrbitPose clamped(const OrbitPose& pose) const;
  // The camera of the clamped pose.
  Camera camera(const OrbitPose& pose) const;

  // The nearest the eye may come: outside every control point of the scene (so that they all
  // lie in front of it and the depth range's near plane needs no clipping), and beyond the
  // scene's own near plane; never nearer than the scene's camera itself.
  Real min_distance() const { return min_distance_; }
  Real max_distance() const { return kMaxDistance; }
  Real start_elevation_degrees() const { return start_elevation_; }

 private:
  static constexpr Real kMaxDistance = 20;

  Camera start_;
  Vec3 up_;                 // unit
  Real start_elevation_;    // of the scene's camera, degrees
  Real min_distance_;       // multiple of the scene's distance
};

// What a bad --orbit-pose is told.
inline constexpr const char* kOrbitPoseExpected =
    "expected AZIMUTH,ELEVATION[,DISTANCE]: degrees about the up vector, degrees towards it, and a multiple of the "
    "scene's distance above 0 (default 1), e.g. 30,10,1.5";

// "AZIMUTH,ELEVATION,DISTANCE" (the distance may be left off: 1), as --orbit-pose takes it;
// nullopt when the text is not that.
std::optional<OrbitPose> parse_orbit_pose(const std::string& text);
// The pose in the same form, each number in as many digits as it takes to read back exactly.
std::string orbit_pose_text(const OrbitPose& pose);

}  // namespace fb76
