#include "renderer/depth_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "renderer/input_error.hpp"

namespace fb76 {

namespace {

struct Extent {
  Real lo = std::numeric_limits<Real>::max(), hi = std::numeric_limits<Real>::lowest();
};

// The eye depths of all control points; a patch file whose points have no finite eye depth (too
// large for double arithmetic once seen from the camera) is named in the error.
Extent eye_depths(const Scene& scene, const ScreenProjection& projection) {
  Extent e;
  for (const SceneObject& object : scene.objects)
    for (const BezierPatch& patch : object.patches)
      for (const Vec3& p : patch.p) {
        const Real z = projection.eye_depth(p);
        if (!std::isfinite(z))
          throw InputError(object.name, 0, "a control point's eye depth is not finite: its coordinates are too large to render");
        e.lo = std::min(e.lo, z);
        e.hi = std::max(e.hi, z);
      }
  if (scene.objects.empty()) e.lo = 0, e.hi = 1;
  return e;
}

std::string number(Real x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace

DepthRange choose_depth_range(const Scene& scene, const ScreenProjection& projection) {
  const Extent e = eye_depths(scene, projection);
  if (!std::isfinite(e.hi - e.lo))
    throw InputError(scene.objects.front().name, 0, "the eye depths of the control points span " + number(e.lo) +
                                                        " .. " + number(e.hi) + ": too wide to render");
  // Evaluating the surface at an extreme control point (a corner) may round a hair beyond it:
  // pad the bounds by far less than a depth code so that such a point is not clipped.
  const Real pad = 1e-9 * (e.hi - e.lo + std::abs(e.hi) + std::abs(e.lo));
  DepthRange r{{scene.near.value_or(e.lo - pad), scene.far.value_or(e.hi + pad)}, {}};
  DepthMapping& d = r.mapping;
  if (projection.projection() == Projection::perspective && !scene.near && !(d.near > 0)) {
    if (e.lo > 0) {
      d.near = e.lo / 2;  // all in front of the eye, nearer than the padding: any near below them
    } else {
      // Nothing at or behind the eye can be projected: keep near a little in front of it.
      d.near = std::max(d.far, Real(1)) * kNearOfFar;
      r.note = "control points lie at or behind the eye (eye depth " + number(e.lo) + "), so near is set to " +
               number(d.near) + " and what lies nearer is clipped; set near in [camera] to choose it";
    }
  }
  if (!(d.far > d.near)) d.far = d.near + 1;  // a flat scene facing the eye: any range will do
  return r;
}

}  // namespace fb76
