// Clark's hierarchical models (Clark 1976; docs/hierarchy.md): a scene as a tree of instances of
// named models. A model is either a patch model (one object's patches and material, in its own
// coordinates) or a group (instances of other models, each with its transform). An instance is
// a reference to its model, not a copy: a model instanced a million times is held once.
//
// Every model carries a bound computed from its control nets: the surface lies in the convex
// hull of its nets, so a box about the control points (and, for a group, about its instances'
// boxes carried into its coordinates) holds everything the model can draw. It is computed once
// per model, children before parents, and shared by every instance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/real.hpp"
#include "renderer/scene.hpp"

namespace fb76 {

// Levels of instances below the scene: the root's own instances are level 1.
inline constexpr int kMaxNesting = 32;

// An axis-aligned box; empty when lo > hi (a group of nothing).
struct Bound {
  Vec3 lo{1e300}, hi{-1e300};
  bool empty() const { return lo.x > hi.x; }
  void add(const Vec3& p);
  void add(const Bound& b, const Mat4& transform);  // b's 8 corners carried by transform
};

struct Instance {
  std::uint32_t model = 0;
  bool identity = true;  // transform is the identity: the points are used as they are
  Mat4 transform{1};     // the model's coordinates into its parent's
  int line = 0;          // of the scene file, for messages
};

// The patch drawn for a whole model when it is too small to descend (docs/hierarchy.md): its
// largest patch, carried into the model's coordinates.
struct Representative {
  std::uint32_t model = 0;  // a patch model
  std::uint32_t patch = 0;
  bool identity = true;
  Mat4 transform{1};
};

struct Model {
  std::string name;
  int line = 0;                           // where the scene defines it
  std::optional<SceneObject> object;      // a patch model: its patches and material
  std::vector<Instance> instances;        // a group
  // Computed by finish_tree:
  Bound bound;
  Representative representative;
  std::uint32_t first_patch = 0;          // a patch model's patches are numbered from here
  int height = 0;                         // levels of instances below it (a patch model: 0)
};

struct SceneTree {
  std::vector<Model> models;
  std::uint32_t root = 0;        // a group: the scene's own objects and instances
  std::uint32_t patch_count = 0; // the patches of all patch models, each once
  std::filesystem::path file;    // the scene file, for messages
};

// Checks the graph of models and computes what Model says is computed. InputError naming the
// file and line: a cycle among models (with their names), a model that nests deeper than
// kMaxNesting. No recursion: a scene may define any number of models.
void finish_tree(SceneTree& tree);

// Composes a parent's world transform with an instance's; identity stays exact.
struct WorldPlacement {
  bool identity = true;
  Mat4 world_from_model{1};
};
WorldPlacement place(const WorldPlacement& parent, const Instance& instance);
WorldPlacement place(const WorldPlacement& parent, const Representative& r);
// A patch of a model placed in the world (the same arithmetic wherever it is needed, so that
// the descent and the flattened scene agree bit for bit).
BezierPatch placed(const BezierPatch& patch, const WorldPlacement& where);

// Every patch of every patch model the tree reaches, placed in the world, in depth-first order
// (the scene's order: objects and instances in turn). Stops after kMaxNesting levels, which
// finish_tree has checked.
using PlacedPatchSink = std::function<void(const SceneObject& object, const BezierPatch& world)>;
void for_each_placed_patch(const SceneTree& tree, const PlacedPatchSink& sink);

// The instances the tree reaches, counted with their multiplicity (a model instanced twice
// counts its subtree twice): patch-model instances (objects) and placed patches; at most kSizeCap.
inline constexpr std::uint64_t kSizeCap = std::uint64_t{1} << 62;
struct TreeSize {
  std::uint64_t objects = 0, patches = 0, nodes = 0;
};
TreeSize expanded_size(const SceneTree& tree);

// The flat scene the tree stands for: every object instance a SceneObject with its patches in
// the world. The flat loop the descent is compared with; it holds every copy (small trees only).
Scene flattened(const Scene& scene);

}  // namespace fb76
