// A texture's row or column index wrapped or clamped as Texture::row() and Texture::column() do,
// for the SIMD kernels that read textures (renderer/texture_rows.cpp,
// renderer/texture_reconstruction.cpp). It lives in each build's lanes namespace
// (renderer/lanes.hpp), so that every build keeps a copy compiled with its own flags, never
// taken for another's.
#pragma once

#include "renderer/lanes.hpp"

namespace fb76::FB76_LANES_NAME(FB76_LANE_WIDTH) {

// Index i of n, repeating or clamped: a division only beyond the next repeat either side.
inline int wrapped(int i, int n, bool clamp) {
  if (i >= 0 && i < n) return i;
  if (clamp) return i < 0 ? 0 : n - 1;
  if (i >= -n && i < 0) return i + n;
  if (i >= n && i < 2 * n) return i - n;
  const int w = i % n;
  return w < 0 ? w + n : w;
}

}  // namespace fb76::FB76_LANES_NAME(FB76_LANE_WIDTH)
