// The arithmetic the renderer's core computes in (`--arith`, `arith` in a scene's [render]
// table; docs/accuracy.md): double precision by default, or host single precision, or DEC
// F_floating as the FP11 computes it, rounding (FT = 0) or chopping (FT = 1).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fb76 {

enum class Arithmetic { double_precision, host_float, fp11, fp11_chop };

inline constexpr const char* kArithmeticNames = "double, float, fp11, fp11-chop";

std::optional<Arithmetic> arithmetic_named(std::string_view name);
std::string arithmetic_name(Arithmetic a);

}  // namespace fb76
