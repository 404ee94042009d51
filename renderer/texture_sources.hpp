// The sources of the patterns in the paper's figures 2-6 (Blinn & Newell 1976: "The texture
// patterns used here were generated before picture synthesis began and stored as 256x256
// element pictures"). Each is made once, by `fb76 generate`, and kept in fixtures/textures/.
#pragma once

#include <cstdint>
#include <vector>

#include "framebuffer/picture_import.hpp"
#include "renderer/texture.hpp"

namespace fb76 {

// Figure 2: a gridwork of dark lines on light ground as a function of (u, v): `cells` lines
// each way, one on every u = k / cells and v = k / cells (so the lines at u = 0 and u = 1 meet
// those of the neighbouring patch), `width` a fraction of a cell; rasterized with 8x8 samples
// per texel (box-filtered, so the edges are not stair-cased before the render filters them).
Texture grid_pattern(int size = 256, int cells = 8, Real width = 0.12);

// Figure 3: a hand-sketched drawing (a house, a tree, the sun, hills), drawn by jittered pen
// strokes of varying pressure; `seed` fixes the jitter.
Texture sketch_pattern(int size = 256, std::uint32_t seed = 1975);

// The spectrum used by fourier_pattern, N x N complex numbers row-major (ky rows, kx columns,
// frequency k at index k mod N): amplitude |k|^-exponent, phases uniform from a seeded
// generator, zero at DC, and X(-k) = conj(X(k)) everywhere (self-conjugate frequencies real),
// the symmetry that makes the inverse transform real.
struct Spectrum {
  int size;
  std::vector<double> re, im;
};
Spectrum fourier_spectrum(int size, std::uint32_t seed, double exponent);

// The inverse 2-D DFT (FFTW3) of a spectrum, real and imaginary parts.
void inverse_dft(const Spectrum& spectrum, std::vector<double>& re, std::vector<double>& im);

// Figure 6: Fourier synthesis: the real part of the inverse transform of fourier_spectrum,
// scaled linearly so that its lowest value is 0 and its highest 1. It tiles without a seam (it
// is periodic by construction).
Texture fourier_pattern(int size = 256, std::uint32_t seed = 1976, double exponent = 1.8);

// Figure 4: a photograph reduced to size x size: the largest centred square, averaged over
// the source pixels each texel covers.
Texture reduce_picture(const GreyPicture& picture, int size = 256);

// For the aliasing measurements: a checkerboard of `squares` x `squares` (black 0.1, white
// 0.9), and a zone plate 0.5 + 0.4 cos(pi r^2 / size) whose local frequency grows with the
// distance r (in texels) from the centre up to the texture's own Nyquist limit at its edges.
Texture checker_pattern(int size = 256, int squares = 32);
Texture zone_plate_pattern(int size = 256);

// Figures 8 and 10: a latitude-longitude map (environment.hpp's convention) of a room seen from
// the middle of the teapot: a tiled floor, walls with windows, a door and a picture, a ceiling
// with four lamps; 4x4 samples per texel.
Texture room_environment(int width = 512, int height = 256);

// 8-bit grey levels of a texture (for writing it as a picture).
std::vector<std::uint8_t> texture_bytes(const Texture& texture);

}  // namespace fb76
