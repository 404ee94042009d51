// The shading in a chosen arithmetic (renderer/arithmetic.hpp), as the subdivision is: double
// precision calls the plain model itself, so the default pictures do not change; host float
// computes it in float; the FP11 and fixed-point modes in F_floating (FT = 0, or FT = 1 for
// fp11-chop), their fixed point being the net's alone. What is computed in the mode: the unit
// normal from the patch's derivatives at the fragment's (u, v), and the lighting model
// (renderer/shading.hpp). What stays in double: the surface point and the view vector (the
// camera's), the texture and environment filters, and the Catmull average of leaves.
#pragma once

#include "renderer/arithmetic.hpp"
#include "renderer/bezier_patch.hpp"
#include "renderer/shading.hpp"

namespace fb76 {

// The unit normal dP/dv x dP/du at (u, v) in the mode's numbers, back in double (exactly);
// `plain` (BezierPatch::frame's) in double, and where the patch is degenerate at (u, v) in any
// mode: there the plain one is the limit the surface approaches.
Vec3 normal_in(Arithmetic a, const BezierPatch& patch, Real u, Real v, const Vec3& plain);

Real intensity_in(Arithmetic a, const Light& light, const SceneObject& o, const SurfaceSample& s);

}  // namespace fb76
