#include "emu/job_warnings.hpp"

#include "renderer/subdivision.hpp"
#include "renderer/work_bound.hpp"

namespace fb76 {

namespace {

std::string count(std::uint64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + ' ' + (n == 1 ? one : many);
}

// Why nothing was stored, from what the subdivision met on its way.
std::string why_empty(const RenderStats& s, const DepthRange& depth) {
  if (s.patches == 0) return "no patch reaches the picture (every one lies outside the view)";
  if (s.subdivision.clipped > 0)
    return "every covered pixel centre lies outside the depth range (" + count(s.subdivision.clipped, "was", "were") +
           " clipped at near " + std::to_string(depth.mapping.near) + " / far " + std::to_string(depth.mapping.far) + ")";
  if (s.subdivision.leaves == 0) return "no piece of any patch came under a pixel inside the view";
  return "no patch covers a pixel centre of the picture (each is smaller than a pixel, or lies between centres)";
}

}  // namespace

std::vector<std::string> job_warnings(const RenderStats& s, const DepthRange& depth) {
  std::vector<std::string> w;
  if (!depth.note.empty()) w.push_back("depth range: " + depth.note);
  if (s.subdivision.bounded > 0)
    w.push_back("the subdivision reached its work bound (" + std::to_string(kVisitsPerPixel) +
                " pieces a pixel; docs/memory-and-bands.md): " + count(s.subdivision.bounded, "piece was", "pieces were") +
                " dropped, so the picture may have holes; a control point very far from the others causes this");
  if (s.hierarchy.bounded > 0)
    w.push_back("the scene tree's descent reached its work bound (nodes and patches per band; docs/hierarchy.md): " +
                count(s.hierarchy.bounded, "node was", "nodes were") +
                " left unvisited, so the picture lacks them; a tree that instances many copies in one place causes this");
  if (s.subdivision.capped > 0)
    w.push_back(count(s.subdivision.capped, "piece", "pieces") +
                " could not be brought under a pixel in " + std::to_string(kMaxLevel) + " halvings and were dropped (a patch far larger on screen "
                "than the picture, or degenerate)");
  if (s.fragments_shaded == 0) w.push_back("the picture is empty: " + why_empty(s, depth));
  return w;
}

}  // namespace fb76
