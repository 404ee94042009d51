#include "renderer/scene_tree.hpp"

#include <algorithm>
#include <utility>

#include "renderer/input_error.hpp"

namespace fb76 {

void Bound::add(const Vec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Bound::add(const Bound& b, const Mat4& transform) {
  if (b.empty()) return;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
    add(Vec3(transform * Vec4(corner, 1)));
  }
}

namespace {

Real diagonal(const Bound& b) { return b.empty() ? -1 : glm::length(b.hi - b.lo); }

// The chain of models under `from` that reaches its height, for the nesting error.
std::string deepest_chain(const SceneTree& tree, std::uint32_t from) {
  std::string chain = tree.models[from].name;
  int shown = 1;
  for (std::uint32_t m = from; !tree.models[m].instances.empty();) {
    std::uint32_t next = tree.models[m].instances.front().model;
    for (const Instance& i : tree.models[m].instances)
      if (tree.models[i.model].height > tree.models[next].height) next = i.model;
    m = next;
    if (++shown <= 6) chain += " -> " + tree.models[m].name;
    else if (tree.models[m].instances.empty()) chain += " -> ... -> " + tree.models[m].name;
  }
  return chain;
}

// Depth-first over the instance graph with an explicit stack: models in post-order (every
// model after all it instances), or the cycle found.
std::vector<std::uint32_t> post_order(const SceneTree& tree) {
  enum : char { unseen, open, done };
  std::vector<char> state(tree.models.size(), unseen);
  std::vector<std::uint32_t> order;
  std::vector<std::pair<std::uint32_t, std::size_t>> stack;  // model, next instance
  for (std::uint32_t start = 0; start < tree.models.size(); ++start) {
    if (state[start] != unseen) continue;
    stack.push_back({start, 0});
    state[start] = open;
    while (!stack.empty()) {
      auto& [m, next] = stack.back();
      const Model& model = tree.models[m];
      if (next == model.instances.size()) {
        state[m] = done;
        order.push_back(m);
        stack.pop_back();
        continue;
      }
      const Instance& instance = model.instances[next++];
      if (state[instance.model] == open) {
        std::string cycle;
        std::size_t k = 0;
        while (stack[k].first != instance.model) ++k;
        for (; k < stack.size(); ++k) cycle += tree.models[stack[k].first].name + " -> ";
        throw InputError(tree.file, instance.line,
                         "a cycle among models: " + cycle + tree.models[instance.model].name +
                             " (a model may not contain itself)");
      }
      if (state[instance.model] == unseen) {
        state[instance.model] = open;
        stack.push_back({instance.model, 0});
      }
    }
  }
  return order;
}

void finish_patch_model(Model& model, std::uint32_t index) {
  Real best = -1;
  const std::vector<BezierPatch>& patches = model.object->patches;
  for (std::uint32_t k = 0; k < patches.size(); ++k) {
    Bound b;
    for (const Vec3& p : patches[k].p) b.add(p);
    model.bound.add(b, Mat4(1));
    if (diagonal(b) > best) best = diagonal(b), model.representative = {index, k, true, Mat4(1)};
  }
}

void finish_group(SceneTree& tree, Model& model) {
  Real best = -1;
  for (const Instance& i : model.instances) {
    const Model& child = tree.models[i.model];
    model.height = std::max(model.height, child.height + 1);
    if (child.bound.empty()) continue;
    Bound b;
    b.add(child.bound, i.transform);
    model.bound.add(b, Mat4(1));
    if (diagonal(b) > best) {
      best = diagonal(b);
      const WorldPlacement p = place(WorldPlacement{i.identity, i.transform}, child.representative);
      model.representative = {child.representative.model, child.representative.patch, p.identity,
                              p.world_from_model};
    }
  }
}

}  // namespace

void finish_tree(SceneTree& tree) {
  std::uint32_t patches = 0;
  for (Model& model : tree.models)
    if (model.object) model.first_patch = patches, patches += static_cast<std::uint32_t>(model.object->patches.size());
  tree.patch_count = patches;
  for (const std::uint32_t m : post_order(tree)) {
    Model& model = tree.models[m];
    model.bound = Bound{};
    model.height = 0;
    if (model.object) finish_patch_model(model, m);
    else finish_group(tree, model);
    if (model.height > kMaxNesting)
      throw InputError(tree.file, model.line,
                       "model '" + model.name + "' nests " + std::to_string(model.height) +
                           " levels of instances, more than the bound of " + std::to_string(kMaxNesting) + ": " +
                           deepest_chain(tree, m));
  }
}

WorldPlacement place(const WorldPlacement& parent, const Instance& instance) {
  if (instance.identity) return parent;
  if (parent.identity) return {false, instance.transform};
  return {false, parent.world_from_model * instance.transform};
}

WorldPlacement place(const WorldPlacement& parent, const Representative& r) {
  return place(parent, Instance{r.model, r.identity, r.transform, 0});
}

BezierPatch placed(const BezierPatch& patch, const WorldPlacement& where) {
  if (where.identity) return patch;
  BezierPatch out;
  for (int k = 0; k < 16; ++k) out.p[k] = Vec3(where.world_from_model * Vec4(patch.p[k], 1));
  return out;
}

namespace {

void walk(const SceneTree& tree, std::uint32_t m, const WorldPlacement& where, int level, const PlacedPatchSink& sink) {
  const Model& model = tree.models[m];
  if (model.object) {
    for (const BezierPatch& patch : model.object->patches) sink(*model.object, placed(patch, where));
    return;
  }
  if (level >= kMaxNesting) return;  // finish_tree refuses deeper trees
  for (const Instance& i : model.instances) walk(tree, i.model, place(where, i), level + 1, sink);
}

}  // namespace

void for_each_placed_patch(const SceneTree& tree, const PlacedPatchSink& sink) {
  walk(tree, tree.root, WorldPlacement{}, 0, sink);
}

TreeSize expanded_size(const SceneTree& tree) {
  // Children before parents, so one pass over the post-order suffices.
  std::vector<TreeSize> size(tree.models.size());
  for (const std::uint32_t m : post_order(tree)) {
    const Model& model = tree.models[m];
    TreeSize& s = size[m];
    s.nodes = 1;
    if (model.object) {
      s.objects = 1;
      s.patches = model.object->patches.size();
    }
    // Saturating: a few lines of a file can stand for 4^32 objects.
    const auto add = [](std::uint64_t& a, std::uint64_t b) { a = b > kSizeCap - a ? kSizeCap : a + b; };
    for (const Instance& i : model.instances) {
      add(s.objects, size[i.model].objects);
      add(s.patches, size[i.model].patches);
      add(s.nodes, size[i.model].nodes);
    }
  }
  return size[tree.root];
}

Scene flattened(const Scene& scene) {
  Scene flat = scene;
  flat.tree = nullptr;
  if (!scene.tree) return flat;
  flat.objects.clear();
  const SceneObject* last = nullptr;
  std::size_t patch = 0;
  for_each_placed_patch(*scene.tree, [&](const SceneObject& object, const BezierPatch& world) {
    // A new object at every instance: the first patch of a model starts it.
    if (&object != last || patch == object.patches.size()) {
      SceneObject copy = object;
      copy.patches.clear();
      flat.objects.push_back(std::move(copy));
      last = &object;
      patch = 0;
    }
    flat.objects.back().patches.push_back(world);
    ++patch;
  });
  return flat;
}

}  // namespace fb76
