// Clark's working set: the part of the scene tree a picture needs in primary store, the models
// its descent opened and the patches it handed to the subdivision. Sizes are those of the
// PDP-11/45 with FP11 single-precision numbers (4 bytes), as docs/hierarchy.md derives them.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/scene_tree.hpp"

namespace fb76 {

inline constexpr std::uint64_t kModelBytes = 26;     // its bound (6 numbers) and a count word
inline constexpr std::uint64_t kMaterialBytes = 16;  // a patch model's shade, glossiness, exponent, reflectivity
inline constexpr std::uint64_t kInstanceBytes = 50;  // a 3x4 transform (12 numbers) and a model word
inline constexpr std::uint64_t kPatchBytes = 192;    // 16 control points of 3 numbers

// What a model's own record occupies: its header and its instance list (not its patches).
std::uint64_t model_bytes(const Model& model);

struct WorkingSet {
  std::vector<std::uint32_t> models;   // indices into SceneTree::models, ascending
  std::vector<std::uint32_t> patches;  // numbered as Model::first_patch numbers them, ascending
  std::uint64_t bytes = 0;             // of the models and patches
  // The instances opened, each named by its path from the root (a hash of the instance
  // numbers along it), ascending: what a scene of unshared models would have to hold.
  std::vector<std::uint64_t> nodes;
};

// Marks what one picture's descent touches, across its bands.
class WorkingSetRecorder {
 public:
  explicit WorkingSetRecorder(const SceneTree& tree);
  void touch_model(std::uint32_t model);
  void touch_patch(std::uint32_t model, std::uint32_t patch);
  void touch_node(std::uint64_t path) { nodes_.push_back(path); }
  WorkingSet result() const;

 private:
  const SceneTree& tree_;
  std::vector<char> model_seen_, patch_seen_;
  std::vector<std::uint64_t> nodes_;
};

// The path of an instance: its parent's and its number in the parent's list.
inline std::uint64_t child_path(std::uint64_t parent, std::size_t instance) {
  return (parent ^ (instance + 1)) * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
}

// How many of `now`'s models and patches `before` held too.
struct SharedCounts {
  std::uint64_t models = 0, patches = 0, nodes = 0;
};
SharedCounts shared_with(const WorkingSet& now, const WorkingSet& before);

}  // namespace fb76
