#include "renderer/subdivision_end.hpp"

namespace fb76 {

std::optional<SubdivisionEnd> subdivision_end_named(std::string_view name) {
  if (name == "pixel") return SubdivisionEnd::pixel;
  if (name == "scan") return SubdivisionEnd::scan;
  return std::nullopt;
}

std::string subdivision_end_name(SubdivisionEnd end) { return end == SubdivisionEnd::scan ? "scan" : "pixel"; }

std::vector<std::string> subdivision_end_names() { return {"pixel", "scan"}; }

}  // namespace fb76
