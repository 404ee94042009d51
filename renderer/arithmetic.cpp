#include "renderer/arithmetic.hpp"

#include <array>
#include <utility>

namespace fb76 {

namespace {
constexpr std::array<std::pair<std::string_view, Arithmetic>, 6> kNames{{
    {"double", Arithmetic::double_precision},
    {"float", Arithmetic::host_float},
    {"fp11", Arithmetic::fp11},
    {"fp11-chop", Arithmetic::fp11_chop},
    {"fixed", Arithmetic::fixed},
    {"fixed-trunc", Arithmetic::fixed_trunc},
}};
}  // namespace

std::optional<Arithmetic> arithmetic_named(std::string_view name) {
  for (const auto& [n, a] : kNames)
    if (n == name) return a;
  return std::nullopt;
}

std::vector<std::string> arithmetic_names() {
  std::vector<std::string> names;
  for (const auto& [n, a] : kNames) names.emplace_back(n);
  return names;
}

std::string arithmetic_name(Arithmetic a) {
  for (const auto& [n, m] : kNames)
    if (m == a) return std::string(n);
  return "?";
}

}  // namespace fb76
