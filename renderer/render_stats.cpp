#include "renderer/render_stats.hpp"

#include <iomanip>
#include <string>

namespace fb76 {

std::ostream& operator<<(std::ostream& os, const RenderStats& s) {
  // Values in a column; a name longer than the column keeps one space before its value.
  const auto line = [&os](const std::string& name, auto value) {
    os << std::left << std::setw(26) << name + ' ' << value << '\n';
  };
  line("bands", s.bands);
  if (s.hierarchy.visited) {
    line("tree nodes visited", s.hierarchy.visited);
    line("tree nodes pruned", s.hierarchy.pruned);
    line("tree nodes drawn coarse", s.hierarchy.coarse);
    line("objects opened", s.hierarchy.opened);
    if (s.hierarchy.bounded) line("tree nodes at the bound", s.hierarchy.bounded);
  }
  line("patches subdivided", s.patches);
  line("patches culled by band", s.patches_culled);
  line("subdivision steps", s.subdivision.splits);
  line("pieces looked at", s.subdivision.visits);
  line("newton iterations", s.subdivision.newton_iterations);
  line("net evaluations", s.subdivision.net_evaluations);
  line("leaves (under a pixel)", s.subdivision.leaves);
  if (s.subdivision.scanned > 0) line("pieces scanned directly", s.subdivision.scanned);
  line("pieces culled", s.subdivision.culled);
  line("capped subdivisions", s.subdivision.capped);
  line("pieces at the work bound", s.subdivision.bounded);
  line("newton failures", s.subdivision.newton_failures);
  line("clipped fragments", s.subdivision.clipped);
  // The FP11 modes' exceptional results (renderer/fp11_float.hpp); none in double precision.
  if (s.arithmetic.underflows || s.arithmetic.errors()) {
    line("FP11 underflows to zero", s.arithmetic.underflows);
    line("FP11 overflows", s.arithmetic.overflows);
    line("FP11 divisions by zero", s.arithmetic.divisions_by_zero);
    line("FP11 bad operands", s.arithmetic.bad_operands);
    line("fixed-point overflows", s.arithmetic.fixed_overflows);
  }
  line("fragments", s.fragments);
  line("depth-test failures", s.depth_test_failures);
  line("fragments shaded", s.fragments_shaded);
  line("patch evaluations", s.patch_evaluations);
  const auto filtering = [&line](const std::string& what, const FilterStats& f) {
    if (f.lookups == 0) return;
    line(what + " lookups", f.lookups);
    line(what + " texels (mean)", static_cast<double>(f.taps) / static_cast<double>(f.lookups));
    line(what + " texels (max)", f.max_taps);
    line(what + " texels weighted", f.weighted);
    line(what + " strided", f.strided);
    line(what + " magnified", f.magnified);
    line(what + " degenerate", f.degenerate);
  };
  filtering("texture", s.texture);
  filtering("environment", s.environment);
  const auto flops = [&os](const char* what, const FloatOps& o) {
    os << std::left << std::setw(26) << what << o.add << " add, " << o.mul << " mul, " << o.div << " div, "
       << o.sqrt << " sqrt, " << o.trig << " trig, " << o.power << " power\n";
  };
  flops("FP ops: subdivision", s.subdivision.ops);
  flops("FP ops: shading", s.shading);
  if (s.texture.lookups) flops("FP ops: texture", s.texture.ops);
  if (s.environment.lookups) flops("FP ops: reflection", s.environment.ops);
  line("renderer word reads", s.renderer_words.word_reads);
  line("renderer word writes", s.renderer_words.word_writes);
  line("machine word reads", s.machine_words.word_reads);
  line("machine word writes", s.machine_words.word_writes);
  line("total word reads", s.total_words().word_reads);
  line("total word writes", s.total_words().word_writes);
  os << std::left << std::setw(26) << "wall time" << std::fixed << std::setprecision(1)
     << s.wall_seconds * 1000 << " ms\n";
  os.unsetf(std::ios::fixed);
  return os;
}

}  // namespace fb76
