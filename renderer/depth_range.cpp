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
  const SceneObject* nearest = nullptr;  // the objects that hold the extremes, for messages
  const SceneObject* farthest = nullptr;
};

// The eye depths of all control points; a patch file whose points have no finite eye depth (too
// large for double arithmetic once seen from the camera) is named in the error, as the scene
// names it ([[object]] patches = ...).
Extent eye_depths(const ScreenProjection& projection, const PatchWalk& walk) {
  Extent e;
  bool any = false;
  walk([&](const SceneObject& object, const BezierPatch& patch) {
    any = true;
    for (const Vec3& p : patch.p) {
      const Real z = projection.eye_depth(p);
      if (!std::isfinite(z))
        throw InputError(object.name, 0, "a control point's eye depth is not finite: its coordinates are too large to render");
      if (z < e.lo) e.lo = z, e.nearest = &object;
      if (z > e.hi) e.hi = z, e.farthest = &object;
    }
  });
  if (!any) e.lo = 0, e.hi = 1;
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
  return choose_depth_range(scene, projection, [&scene](const PatchVisit& visit) {
    for (const SceneObject& object : scene.objects)
      for (const BezierPatch& patch : object.patches) visit(object, patch);
  });
}

DepthRange choose_depth_range(const Scene& scene, const ScreenProjection& projection, const PatchWalk& walk) {
  const Extent e = eye_depths(projection, walk);
  if (!std::isfinite(e.hi - e.lo))
    throw InputError(e.farthest->name, 0, "its control points' eye depths reach " + number(e.hi) + ", those of " +
                                              e.nearest->name + " " + number(e.lo) + ": too wide a span to render");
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
  if (!(d.far > d.near)) {
    // A flat scene facing the eye (any range will do), or one near or far the scene gives that
    // lies beyond all its points: the other plane moves, never the one the scene gave.
    if (scene.far && !scene.near) {
      d.near = d.far - 1;
      r.note = "the scene's far " + number(d.far) + " lies nearer than all its control points, so near is set to " +
               number(d.near) + "; set near in [camera] too";
    } else {
      d.far = d.near + 1;
      if (scene.near)
        r.note = "the scene's near " + number(d.near) + " lies beyond all its control points, so far is set to " +
                 number(d.far) + "; set far in [camera] too";
    }
  }
  return r;
}

}  // namespace fb76
