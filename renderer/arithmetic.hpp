// The arithmetic the renderer's core computes in (`--arith`, `arith` in a scene's [render]
// table; docs/accuracy.md): double precision by default, or host single precision, or DEC
// F_floating as the FP11 computes it, rounding (FT = 0) or chopping (FT = 1), or the control
// net in Q16.16 fixed point halved by a rounding or a truncating shift, the rest in F_floating
// with FT = 0 (renderer/fixed_point.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fb76 {

enum class Arithmetic { double_precision, host_float, fp11, fp11_chop, fixed, fixed_trunc };

inline constexpr const char* kArithmeticNames = "double, float, fp11, fp11-chop, fixed, fixed-trunc";

std::optional<Arithmetic> arithmetic_named(std::string_view name);
std::string arithmetic_name(Arithmetic a);
std::vector<std::string> arithmetic_names();  // every mode's, in the order of kArithmeticNames

}  // namespace fb76
