// Whether the four-lane builds of the SIMD kernels (renderer/newton_lanes.hpp,
// renderer/texture_rows.hpp, renderer/texture_columns.hpp, renderer/texture_reconstruction.hpp,
// renderer/patch_frames.hpp, renderer/net_projection.hpp) can run here: they were built
// (x86-64) and the processor has AVX2. Asked of the processor once.
#pragma once

namespace fb76 {

bool avx2_lanes_available();

}  // namespace fb76
