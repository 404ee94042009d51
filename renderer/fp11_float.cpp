#include "renderer/fp11_float.hpp"

namespace fb76 {

Fp11Errors& fp11_errors() {
  thread_local Fp11Errors errors;
  return errors;
}

namespace fp11 {

void note(Status s) {
  Fp11Errors& e = fp11_errors();
  switch (s) {
    case Status::overflow: ++e.overflows; break;
    case Status::underflow: ++e.underflows; break;
    case Status::divide_by_zero: ++e.divisions_by_zero; break;
    case Status::bad_operand: ++e.bad_operands; break;
    case Status::exact_or_rounded: break;
  }
}

}  // namespace fp11
}  // namespace fb76
