#include "emu/commands/arithmetic_accuracy.hpp"


#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "emu/band_scheduler.hpp"
#include "framebuffer/image_library.hpp"
#include "framebuffer/output_file.hpp"
#include "framebuffer/picture_export.hpp"
#include "renderer/scene_reader.hpp"
#include "renderer/screen_scene.hpp"
#include "renderer/shading.hpp"

namespace fb76 {

namespace {

constexpr int kSize = 512;  // the Utah layout's picture

double angle_degrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / std::numbers::pi;
}

// What the lighting model gives at the reference's surface point, or nothing where the object's
// pattern or environment would enter (the reference knows the geometry only).
std::optional<double> reference_intensity(const Scene& scene, const ScreenProjection& projection,
                                          const std::vector<const SceneObject*>& owner,
                                          const std::vector<const BezierPatch*>& patch, const test::ReferenceHit& hit) {
  const SceneObject& object = *owner[hit.patch];
  if (object.texture || object.reflectivity > 0) return std::nullopt;
  SurfaceSample s;
  s.v = projection.to_viewer(patch[hit.patch]->frame(hit.u, hit.v).position);
  s.n = hit.normal;
  return intensity(scene.light, object, s);
}

bool written(const Film& film, int x, int y) { return film.depth[film.index(x, y)] != DepthWord::max_code; }

bool neighbours_written(const Film& film, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= film.width || ny >= film.height || !written(film, nx, ny)) return false;
    }
  return true;
}

}  // namespace

void ErrorSummary::add(double e) { ++count, max = std::max(max, e), sum += e; }

TracedReference::TracedReference(const Scene& s, int w, int h)
    : scene(s), width(w), height(h), tracer(s, w, h), hits(static_cast<std::size_t>(w) * h) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto& hit = hits[static_cast<std::size_t>(y) * w + x];
      hit = tracer.trace(x + 0.5, y + 0.5);
      covered += hit.has_value();
    }
}

bool TracedReference::unsure(int x, int y) const {
  const bool centre = hits[static_cast<std::size_t>(y) * width + x].has_value();
  for (double dx : {-0.1, 0.0, 0.1})
    for (double dy : {-0.1, 0.0, 0.1})
      if (tracer.trace(x + 0.5 + dx, y + 0.5 + dy).has_value() != centre) return true;
  return false;
}

ModeAccuracy measure_mode(const TracedReference& reference, Arithmetic arith) {
  Scene scene = reference.scene;
  scene.arith = arith;
  Memory memory;
  std::vector<std::optional<StoredFragment>> stored(static_cast<std::size_t>(kSize) * kSize);
  JobHooks hooks;
  hooks.render.after_store = [&stored](const StoredFragment& f) {
    stored[static_cast<std::size_t>(f.y) * kSize + f.x] = f;  // the last store is the one seen
  };
  const JobResult job = run_job(scene, BandLayout::utah(), memory, hooks);

  ModeAccuracy m;
  m.arith = arith;
  m.film = job.film;
  m.depth_lsb = job.depth.lsb();
  m.newton_failures = job.stats.subdivision.newton_failures;
  m.capped = job.stats.subdivision.capped;
  m.newton_iterations = job.stats.subdivision.newton_iterations;
  m.splits = job.stats.subdivision.splits;
  m.arithmetic = job.stats.arithmetic;
  m.host_seconds = job.stats.wall_seconds;
  m.emulated_seconds = job.time.total().nominal;

  const ScreenProjection projection(scene.camera, kSize, kSize);
  std::vector<const SceneObject*> owner;
  std::vector<const BezierPatch*> patch;
  for (const SceneObject& o : scene.objects)
    for (const BezierPatch& p : o.patches) owner.push_back(&o), patch.push_back(&p);

  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kSize + x;
      const auto& hit = reference.hits[i];
      const bool ours = written(m.film, x, y);
      if (hit.has_value() != ours) {
        ++m.coverage_disagreements;
        if (!reference.unsure(x, y)) ++m.unexplained;
      }
      if (hit && !ours && neighbours_written(m.film, x, y)) ++m.holes;
      if (!hit || !ours || !stored[i]) continue;
      const double true_code = (hit->eye_depth - job.depth.near) / m.depth_lsb;
      const double depth_error = std::abs(m.film.depth[i] - true_code);
      if (depth_error > kWrongSurface) {
        ++m.wrong_surface;
        char note[200];
        std::snprintf(note, sizeof note, "pixel (%d, %d): code %d, the reference's %.1f; patch %zu at (%.6f, %.6f), "
                      "the reference's patch %zu at (%.6f, %.6f)", x, y, m.film.depth[i], true_code, stored[i]->patch,
                      stored[i]->u, stored[i]->v, hit->patch, hit->u, hit->v);
        m.wrong_surface_pixels.emplace_back(note);
      }
      if (depth_error > kWrongSurface) continue;  // counted apart: its errors are not the arithmetic's
      m.depth_codes.add(depth_error);
      m.normal_degrees.add(angle_degrees(stored[i]->normal, hit->normal));
      if (const auto want = reference_intensity(scene, projection, owner, patch, *hit))
        m.intensity_codes.add(std::abs(m.film.intensity[i] - std::clamp(*want, 0.0, 1.0) * IntensityWord::max_code));
    }
  return m;
}

namespace {

struct Colour {
  double r, g, b;
};

// Blue for nearer than double, red for farther, dark grey for no difference.
Colour diverging(double t) {
  t = std::clamp(t, -1.0, 1.0);
  const Colour zero{60, 60, 60}, low{40, 110, 255}, high{255, 70, 40};
  const Colour& end = t < 0 ? low : high;
  const double a = std::abs(t);
  return {zero.r + (end.r - zero.r) * a, zero.g + (end.g - zero.g) * a, zero.b + (end.b - zero.b) * a};
}

void put(std::vector<std::uint8_t>& rgb, int width, int x, int y, Colour c) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  rgb[i] = static_cast<std::uint8_t>(std::lround(c.r));
  rgb[i + 1] = static_cast<std::uint8_t>(std::lround(c.g));
  rgb[i + 2] = static_cast<std::uint8_t>(std::lround(c.b));
}

constexpr Colour kOnlyThisMode{40, 220, 80}, kOnlyDouble{230, 40, 230}, kNeither{0, 0, 0};
constexpr int kLegend = 64;  // rows below the picture for the colour bar and its labels

void label(RgbImage& image, int x, int y, const std::string& s, const std::string& font, TextAlignX align) {
  try {
    image_library().draw_text(image, x, y, s, {font, 14, {0, 0, 0}, align, TextAlignY::baseline});
  } catch (const ImageLibraryError& e) {
    throw FileError("cannot draw the error picture's text with the font " + font + ": " + e.what());
  }
}

std::string codes(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+g", v);
  return text;
}

}  // namespace

void write_error_picture(const ModeAccuracy& mode, const ModeAccuracy& double_mode, double scale,
                         const std::filesystem::path& png, const std::string& font) {
  const int width = mode.film.width, height = mode.film.height + kLegend;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width) * height * 3, 255);
  for (int y = 0; y < mode.film.height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool ours = written(mode.film, x, y), theirs = written(double_mode.film, x, y);
      const std::size_t i = mode.film.index(x, y);
      const double d = static_cast<double>(mode.film.depth[i]) - double_mode.film.depth[i];
      put(rgb, width, x, y, ours && theirs ? diverging(d / scale) : ours ? kOnlyThisMode : theirs ? kOnlyDouble : kNeither);
    }
  // The bar: -scale .. +scale codes across the middle 3/4 of the width.
  const int bar_x0 = width / 8, bar_x1 = width - width / 8, bar_y0 = mode.film.height + 26, bar_y1 = bar_y0 + 16;
  for (int x = bar_x0; x < bar_x1; ++x)
    for (int y = bar_y0; y < bar_y1; ++y)
      put(rgb, width, x, y, diverging(2.0 * (x - bar_x0) / (bar_x1 - 1 - bar_x0) - 1));
  RgbImage image = RgbImage::from_bytes(width, height, rgb);
  const int text_y = bar_y1 + 16;
  label(image, bar_x0, text_y, codes(-scale) + " codes (nearer)", font, TextAlignX::left);
  label(image, width / 2, mode.film.height + 18, "depth: " + arithmetic_name(mode.arith) + " minus double", font,
        TextAlignX::centre);
  label(image, bar_x1, text_y, codes(scale) + " (farther)", font, TextAlignX::right);
  export_png8(png, width, height, 3, image.bytes());
}

Scene shared_edge_scene(double extent) {
  // As in tests/renderer/coverage_test.cpp: a plain rectangle cut along a cubic.
  const double x0 = 100.35, x1 = 420.8, y0 = 60.15, y1 = 380.6, split = 130.4;
  const std::array<double, 4> edge_x = {split, split + 40, split - 25, split + 8};
  BezierPatch left, right;
  for (int i = 0; i < 4; ++i) {
    const double y = y0 + (y1 - y0) * i / 3.0;
    for (int j = 0; j < 4; ++j) {
      left.p[4 * i + j] = extent * Vec3(x0 + (edge_x[i] - x0) * j / 3.0, y, 0);
      right.p[4 * i + j] = extent * Vec3(edge_x[i] + (x1 - edge_x[i]) * j / 3.0, y, 0);
    }
  }
  Scene s;
  // Orthographic, one world unit a pixel, (0, 0) at the top-left corner.
  s.camera.projection = Projection::orthographic;
  s.camera.ortho_height = kSize;
  s.camera.eye = Vec3(kSize / 2.0, kSize / 2.0, -10);
  s.camera.look_at = Vec3(kSize / 2.0, kSize / 2.0, 0);
  s.camera.up = Vec3(0, -1, 0);
  s.light = Light{Vec3(0, 0, -1), 0.1};  // from the eye's side
  // A flat scene's tight depth range is empty: give it one, so that no mode clips the plane.
  s.near = 5;
  s.far = 15;
  s.objects.push_back(SceneObject{"shared edge", {left, right}, 0.8, nullptr});
  return s;
}

Scene floor_scene() {
  Scene s;
  s.camera.eye = Vec3(0.3, 0, 1);
  s.camera.look_at = Vec3(0.3, 10, 0.2);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.fov_degrees = 60;
  s.light = Light{Vec3(0, 0, 1), 0.1};
  BezierPatch floor;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) floor.p[4 * i + j] = Vec3(-6 + 12 * i / 3.0, -8 + 30 * j / 3.0, 0);
  s.objects.push_back(SceneObject{"floor", {floor}, 0.8, nullptr});
  return s;
}

Scene accuracy_scene(const std::string& name) {
  if (name == "shared-edge") return shared_edge_scene();
  if (name == "floor") return floor_scene();
  return read_scene(name);
}

}  // namespace fb76
