#include "renderer/fixed_point.hpp"

namespace fb76::fixed {

void note_overflow() { ++fp11_errors().fixed_overflows; }

}  // namespace fb76::fixed
