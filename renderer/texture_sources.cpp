#include "renderer/texture_sources.hpp"

#include <fftw3.h>

#include <algorithm>
#include <limits>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace fb76 {

Texture grid_pattern(int size, int cells, Real width) {
  constexpr int kSamples = 8;
  std::vector<float> texels(static_cast<std::size_t>(size) * size);
  // Distance, in cells, from coordinate c (in [0, 1]) to the nearest line k / cells.
  const auto on_line = [cells, width](Real c) {
    const Real x = c * cells;
    return std::abs(x - std::round(x)) < width / 2;
  };
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      int dark = 0;
      for (int b = 0; b < kSamples; ++b)
        for (int a = 0; a < kSamples; ++a) {
          const Real u = (i + (a + Real(0.5)) / kSamples) / size, v = (j + (b + Real(0.5)) / kSamples) / size;
          dark += on_line(u) || on_line(v);
        }
      const Real f = static_cast<Real>(dark) / (kSamples * kSamples);
      texels[static_cast<std::size_t>(j) * size + i] = static_cast<float>(0.92 - 0.82 * f);
    }
  return Texture(size, size, std::move(texels), WrapMode::repeat);
}

namespace {

struct Stroke {
  std::vector<Vec2> points;  // in [0, 1]^2, y down
};

// The drawing, as a child might sketch it: pen strokes in picture coordinates.
std::vector<Stroke> sketch_strokes() {
  std::vector<Stroke> s;
  const auto line = [&s](std::initializer_list<Vec2> p) { s.push_back({p}); };
  const auto circle = [&s](Vec2 c, Real r, Real from = 0, Real to = 2 * std::numbers::pi) {
    Stroke st;
    for (int k = 0; k <= 40; ++k) {
      const Real a = from + (to - from) * k / 40;
      st.points.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    s.push_back(st);
  };
  line({{0.02, 0.80}, {0.30, 0.74}, {0.55, 0.78}, {0.80, 0.72}, {0.98, 0.76}});  // ground
  line({{0.00, 0.55}, {0.18, 0.42}, {0.34, 0.50}, {0.52, 0.36}, {0.70, 0.48}});  // hills
  line({{0.18, 0.78}, {0.18, 0.52}, {0.46, 0.52}, {0.46, 0.77}});                // house walls
  line({{0.14, 0.54}, {0.32, 0.36}, {0.50, 0.54}});                              // roof
  line({{0.27, 0.77}, {0.27, 0.64}, {0.34, 0.64}, {0.34, 0.77}});                // door
  line({{0.37, 0.58}, {0.43, 0.58}, {0.43, 0.64}, {0.37, 0.64}, {0.37, 0.58}});  // window
  line({{0.40, 0.58}, {0.40, 0.64}});
  line({{0.37, 0.61}, {0.43, 0.61}});
  line({{0.40, 0.43}, {0.40, 0.36}, {0.44, 0.36}, {0.44, 0.47}});                // chimney
  line({{0.42, 0.33}, {0.45, 0.28}, {0.41, 0.24}, {0.46, 0.19}});                // smoke
  line({{0.76, 0.74}, {0.77, 0.56}});                                            // tree trunk
  line({{0.79, 0.74}, {0.79, 0.56}});
  circle({0.78, 0.47}, 0.11);                                                    // tree crown
  circle({0.80, 0.15}, 0.07);                                                    // sun
  for (int k = 0; k < 10; ++k) {
    const Real a = k * std::numbers::pi / 5;
    const Vec2 d(std::cos(a), std::sin(a));
    line({Vec2(0.80, 0.15) + 0.09 * d, Vec2(0.80, 0.15) + 0.13 * d});
  }
  line({{0.08, 0.20}, {0.12, 0.17}, {0.16, 0.20}});                              // birds
  line({{0.20, 0.14}, {0.23, 0.12}, {0.26, 0.14}});
  line({{0.55, 0.86}, {0.58, 0.82}, {0.61, 0.86}, {0.64, 0.82}, {0.67, 0.86}});  // flowers' grass
  return s;
}

// Distance from p to the segment a-b.
Real segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const Real len2 = glm::dot(d, d);
  const Real t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, Real(0), Real(1)) : 0;
  return glm::length(p - (a + t * d));
}

}  // namespace

Texture sketch_pattern(int size, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<Real> jitter(0, 0.0035);
  std::uniform_real_distribution<Real> pressure(0.55, 1.0);
  std::vector<float> ink(static_cast<std::size_t>(size) * size, 0);
  for (const Stroke& stroke : sketch_strokes()) {
    // A hand never follows the line: resample every ~1/100 and wander smoothly off it.
    std::vector<Vec2> pts;
    Vec2 drift(0);
    for (std::size_t k = 0; k + 1 < stroke.points.size(); ++k) {
      const Vec2 a = stroke.points[k], b = stroke.points[k + 1];
      const int n = std::max(2, static_cast<int>(glm::length(b - a) * 100));
      for (int m = 0; m < n; ++m) {
        // One draw after the other: the order of a call's arguments is the compiler's choice
        // (g++ takes the last first, and the committed sketch is g++'s).
        const Real dy = jitter(rng);
        const Real dx = jitter(rng);
        drift = drift * Real(0.8) + Vec2(dx, dy);
        pts.push_back(a + (b - a) * (static_cast<Real>(m) / n) + drift);
      }
    }
    pts.push_back(stroke.points.back() + drift);
    const Real weight = pressure(rng);
    const Real half_width = (0.9 + 0.6 * weight) / size;  // in picture units
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Vec2 a = pts[k], b = pts[k + 1];
      const int i0 = std::max(0, static_cast<int>((std::min(a.x, b.x) - 3 * half_width) * size));
      const int i1 = std::min(size - 1, static_cast<int>((std::max(a.x, b.x) + 3 * half_width) * size));
      const int j0 = std::max(0, static_cast<int>((std::min(a.y, b.y) - 3 * half_width) * size));
      const int j1 = std::min(size - 1, static_cast<int>((std::max(a.y, b.y) + 3 * half_width) * size));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const Real d = segment_distance(Vec2((i + 0.5) / size, (j + 0.5) / size), a, b) / half_width;
          const Real cover = std::clamp(1.5 - d, Real(0), Real(1)) * weight;
          float& t = ink[static_cast<std::size_t>(j) * size + i];
          t = std::max(t, static_cast<float>(cover));
        }
    }
  }
  std::vector<float> texels(ink.size());
  for (std::size_t k = 0; k < ink.size(); ++k) texels[k] = 0.95f - 0.85f * ink[k];  // pencil on paper
  return Texture(size, size, std::move(texels), WrapMode::clamp);
}

Spectrum fourier_spectrum(int size, std::uint32_t seed, double exponent) {
  Spectrum sp{size, std::vector<double>(static_cast<std::size_t>(size) * size, 0),
              std::vector<double>(static_cast<std::size_t>(size) * size, 0)};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi);
  const auto index = [size](int kx, int ky) {
    return static_cast<std::size_t>(((ky % size) + size) % size) * size + ((kx % size) + size) % size;
  };
  const int half = size / 2;
  for (int ky = -half + 1; ky <= half; ++ky)
    for (int kx = -half + 1; kx <= half; ++kx) {
      const std::size_t here = index(kx, ky), mirror = index(-kx, -ky);
      if (mirror < here) continue;  // set with its partner
      if (kx == 0 && ky == 0) continue;
      const double amplitude = std::pow(std::hypot(kx, ky), -exponent);
      if (here == mirror) {  // self-conjugate (on the Nyquist lines): real
        sp.re[here] = amplitude * (rng() % 2 ? 1 : -1);
        continue;
      }
      const double a = phase(rng);
      sp.re[here] = amplitude * std::cos(a), sp.im[here] = amplitude * std::sin(a);
      sp.re[mirror] = sp.re[here], sp.im[mirror] = -sp.im[here];
    }
  return sp;
}

void inverse_dft(const Spectrum& sp, std::vector<double>& re, std::vector<double>& im) {
  const std::size_t n = static_cast<std::size_t>(sp.size) * sp.size;
  fftw_complex* data = fftw_alloc_complex(n);
  for (std::size_t k = 0; k < n; ++k) data[k][0] = sp.re[k], data[k][1] = sp.im[k];
  fftw_plan plan = fftw_plan_dft_2d(sp.size, sp.size, data, data, FFTW_BACKWARD, FFTW_ESTIMATE);
  fftw_execute(plan);
  re.resize(n), im.resize(n);
  for (std::size_t k = 0; k < n; ++k) re[k] = data[k][0], im[k] = data[k][1];
  fftw_destroy_plan(plan);
  fftw_free(data);
}

Texture fourier_pattern(int size, std::uint32_t seed, double exponent) {
  std::vector<double> re, im;
  inverse_dft(fourier_spectrum(size, seed, exponent), re, im);
  const auto [lo, hi] = std::minmax_element(re.begin(), re.end());
  std::vector<float> texels(re.size());
  for (std::size_t k = 0; k < re.size(); ++k) texels[k] = static_cast<float>((re[k] - *lo) / (*hi - *lo));
  return Texture(size, size, std::move(texels), WrapMode::repeat);
}

Texture reduce_picture(const GreyPicture& picture, int size) {
  const int side = std::min(picture.width, picture.height);
  if (side < 1) throw std::invalid_argument("reduce_picture: empty picture");
  const int x0 = (picture.width - side) / 2, y0 = (picture.height - side) / 2;
  std::vector<float> texels(static_cast<std::size_t>(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      // The source pixels whose centres fall in this texel's square (at least one).
      const int a0 = x0 + i * side / size, a1 = std::max(a0 + 1, x0 + (i + 1) * side / size);
      const int b0 = y0 + j * side / size, b1 = std::max(b0 + 1, y0 + (j + 1) * side / size);
      double sum = 0;
      for (int b = b0; b < b1; ++b)
        for (int a = a0; a < a1; ++a) sum += picture.pixels[static_cast<std::size_t>(b) * picture.width + a];
      texels[static_cast<std::size_t>(j) * size + i] = static_cast<float>(sum / ((a1 - a0) * (b1 - b0)));
    }
  return Texture(size, size, std::move(texels), WrapMode::clamp);
}

Texture checker_pattern(int size, int squares) {
  std::vector<float> texels(static_cast<std::size_t>(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      texels[static_cast<std::size_t>(j) * size + i] = ((i * squares / size + j * squares / size) % 2) ? 0.9f : 0.1f;
  return Texture(size, size, std::move(texels), WrapMode::repeat);
}

Texture zone_plate_pattern(int size) {
  std::vector<float> texels(static_cast<std::size_t>(size) * size);
  const Real c = size / Real(2);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const Real x = i + Real(0.5) - c, y = j + Real(0.5) - c;
      texels[static_cast<std::size_t>(j) * size + i] =
          static_cast<float>(0.5 + 0.4 * std::cos(std::numbers::pi * (x * x + y * y) / size));
    }
  return Texture(size, size, std::move(texels), WrapMode::clamp);
}

namespace {

// What a ray from the room's centre (the teapot's middle) in direction d sees. The room is the
// box [-6, 6] x [-6, 6] x [-1.5, 3.5] around it (the floor under the teapot's base).
Real room_radiance(const Vec3& d) {
  constexpr Real half = 6, floor_z = -1.5, ceiling_z = 3.5;
  Real t = std::numeric_limits<Real>::max();
  int face = -1;  // 0 +x, 1 -x, 2 +y, 3 -y, 4 floor, 5 ceiling
  const auto hit = [&](Real plane, Real component, int which) {
    if (component == 0) return;
    const Real k = plane / component;
    if (k > 0 && k < t) t = k, face = which;
  };
  hit(half, d.x, 0), hit(-half, d.x, 1), hit(half, d.y, 2), hit(-half, d.y, 3), hit(floor_z, d.z, 4), hit(ceiling_z, d.z, 5);
  const Vec3 q = t * d;
  const auto in = [](Real a, Real lo, Real hi) { return a >= lo && a <= hi; };
  const auto window = [&](Real a, Real z, Real a0, Real a1) {  // a pane of four with a frame
    if (!in(a, a0, a1) || !in(z, 0.2, 2.6)) return Real(-1);
    const Real mid_a = (a0 + a1) / 2, mid_z = 1.4;
    if (std::abs(a - mid_a) < 0.06 || std::abs(z - mid_z) < 0.06) return Real(0.15);   // mullions
    if (a - a0 < 0.1 || a1 - a < 0.1 || z - 0.2 < 0.1 || 2.6 - z < 0.1) return Real(0.2);  // frame
    return Real(1.0);  // daylight
  };
  switch (face) {
    case 4: {  // floor: tiles of one unit
      const int tile = static_cast<int>(std::floor(q.x)) + static_cast<int>(std::floor(q.y));
      return (tile % 2 == 0) ? 0.42 : 0.22;
    }
    case 5: {  // ceiling with four lamps
      for (Real lx : {-2.5, 2.5})
        for (Real ly : {-2.5, 2.5})
          if (std::hypot(q.x - lx, q.y - ly) < 0.6) return 1.0;
      return 0.62;
    }
    default: {
      const Real a = face <= 1 ? q.y : q.x, z = q.z;  // along the wall, and height
      if (z < floor_z + 0.25) return 0.12;             // skirting board
      Real w = -1;
      if (face == 3) w = std::max(window(a, z, -4.5, -1.5), window(a, z, 1.5, 4.5));  // behind the camera
      if (face == 0) w = window(a, z, -1.5, 1.5);
      if (w >= 0) return w;
      if (face == 1 && in(a, -1.0, 0.6) && in(z, floor_z, 1.9)) return 0.08;  // a door
      if (face == 2 && in(a, -1.8, 1.8) && in(z, 0.3, 2.4)) {                  // a picture
        return (in(a, -1.6, 1.6) && in(z, 0.5, 2.2)) ? 0.35 + 0.25 * std::sin(3 * a) * std::cos(2 * z) : 0.05;
      }
      return 0.55;
    }
  }
}

}  // namespace

Texture room_environment(int width, int height) {
  std::vector<float> texels(static_cast<std::size_t>(width) * height);
  constexpr int n = 4;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      Real sum = 0;
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
          const Real azimuth = ((i + (a + 0.5) / n) / width) * 2 * std::numbers::pi - std::numbers::pi;
          const Real polar = ((j + (b + 0.5) / n) / height) * std::numbers::pi;
          sum += room_radiance(Vec3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)));
        }
      texels[static_cast<std::size_t>(j) * width + i] = static_cast<float>(sum / (n * n));
    }
  return Texture(width, height, std::move(texels), WrapMode::repeat, WrapMode::clamp);
}

std::vector<std::uint8_t> texture_bytes(const Texture& texture) {
  std::vector<std::uint8_t> bytes(texture.texels().size());
  for (std::size_t k = 0; k < bytes.size(); ++k)
    bytes[k] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(texture.texels()[k], 0.0f, 1.0f)));
  return bytes;
}

}  // namespace fb76
