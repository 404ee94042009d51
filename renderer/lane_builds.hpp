// Which of the wider builds of the SIMD kernels can run here: they were built (x86-64) and the
// processor has what they need. Four lanes with AVX2 (renderer/newton_lanes.hpp,
// renderer/texture_rows.hpp, renderer/texture_columns.hpp, renderer/texture_reconstruction.hpp,
// renderer/patch_frames.hpp, renderer/net_projection.hpp, renderer/piece_shape.hpp); eight with
// AVX-512 (F and DQ) for Newton's lanes and the texture's rows and columns, the kernels that
// gained from it (docs/benchmarks-log.md, "Newton in eight lanes, 32 centres a batch" and "The
// texture's rows eight side by side"). Each is asked of the processor once.
#pragma once

namespace fb76 {

bool avx2_lanes_available();
bool avx512_lanes_available();

}  // namespace fb76
