#include "renderer/working_set.hpp"

#include <algorithm>
#include <iterator>
#include <type_traits>

namespace fb76 {

std::uint64_t model_bytes(const Model& model) {
  return kModelBytes + (model.object ? kMaterialBytes : 0) + kInstanceBytes * model.instances.size();
}

WorkingSetRecorder::WorkingSetRecorder(const SceneTree& tree)
    : tree_(tree), model_seen_(tree.models.size(), 0), patch_seen_(tree.patch_count, 0) {}

void WorkingSetRecorder::touch_model(std::uint32_t model) { model_seen_[model] = 1; }

void WorkingSetRecorder::touch_patch(std::uint32_t model, std::uint32_t patch) {
  model_seen_[model] = 1;
  patch_seen_[tree_.models[model].first_patch + patch] = 1;
}

WorkingSet WorkingSetRecorder::result() const {
  WorkingSet w;
  for (std::uint32_t m = 0; m < model_seen_.size(); ++m)
    if (model_seen_[m]) w.models.push_back(m), w.bytes += model_bytes(tree_.models[m]);
  for (std::uint32_t p = 0; p < patch_seen_.size(); ++p)
    if (patch_seen_[p]) w.patches.push_back(p), w.bytes += kPatchBytes;
  w.nodes = nodes_;
  std::sort(w.nodes.begin(), w.nodes.end());
  w.nodes.erase(std::unique(w.nodes.begin(), w.nodes.end()), w.nodes.end());
  return w;
}

SharedCounts shared_with(const WorkingSet& now, const WorkingSet& before) {
  const auto common = [](const auto& a, const auto& b) {
    std::vector<typename std::decay_t<decltype(a)>::value_type> both;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
    return static_cast<std::uint64_t>(both.size());
  };
  return {common(now.models, before.models), common(now.patches, before.patches), common(now.nodes, before.nodes)};
}

}  // namespace fb76
