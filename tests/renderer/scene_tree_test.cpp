// Scene trees and their descent (renderer/scene_tree.hpp, renderer/scene_descent.hpp,
// docs/hierarchy.md): the format's errors, counts of a small tree worked out by hand, pruning
// that never loses a pixel, and LOD off equal to the flat loop bit for bit.
#include "renderer/scene_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <string>

#include "emu/band_scheduler.hpp"
#include "emu/commands/city_scene.hpp"
#include "emu/commands/patch_file_text.hpp"
#include "renderer/input_error.hpp"
#include "renderer/scene_reader.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

class SceneTrees : public ::testing::Test {
 protected:
  SceneTrees() {
    std::ofstream(dir / "building.txt") << patch_file_text(building_patches(), "test building");
    std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
  }

  Scene read(const std::string& body) {
    std::ofstream(dir / "scene.toml") << body;
    return read_scene(dir / "scene.toml");
  }

  // The error for a scene, without the file name in front.
  std::string error_of(const std::string& body) {
    try {
      read(body);
    } catch (const InputError& e) {
      const std::string what = e.what();
      const std::string prefix = (dir / "scene.toml").string() + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(prefix.size());
    }
    ADD_FAILURE() << "no error for:\n" << body;
    return "";
  }

  test::TempDir dir;
  // Looking straight down on the ground from 20 above, 20 units across the picture.
  const std::string camera =
      "[camera]\neye = [0, 0, 20]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\nprojection = \"orthographic\"\n"
      "height = 20\nnear = 1\nfar = 40\n";
  const std::string building = "[models.building]\npatches = \"building.txt\"\n";
};

JobResult render(const Scene& scene, const BandLayout& layout) {
  Memory memory(layout.memory_words());
  return run_job(scene, layout, memory);
}

TEST_F(SceneTrees, FlatScenesHaveNoTree) {
  const Scene s = read(camera + "[[object]]\npatches = \"building.txt\"\n");
  EXPECT_FALSE(s.tree);
  EXPECT_EQ(s.objects.size(), 1u);
}

TEST_F(SceneTrees, ObjectsBecomeTheRootsChildrenAndBoundsComeFromTheNets) {
  const Scene s = read(camera + building + "[[object]]\npatches = \"building.txt\"\ntranslate = [10, 0, 0]\n" +
                       "[[instance]]\nmodel = \"building\"\ntranslate = [0, 0, 1]\nscale = 2\n");
  ASSERT_TRUE(s.tree);
  EXPECT_TRUE(s.objects.empty());
  const SceneTree& t = *s.tree;
  const Model& root = t.models[t.root];
  ASSERT_EQ(root.instances.size(), 2u);
  EXPECT_TRUE(root.instances[0].identity);   // the [[object]], already in the world
  EXPECT_FALSE(root.instances[1].identity);  // the instance
  // The building: 5 x 5 x 7 on the ground; the object at x = 10, the instance doubled and lifted.
  EXPECT_EQ(t.models[0].bound.lo, Vec3(-2.5, -2.5, 0));
  EXPECT_EQ(t.models[0].bound.hi, Vec3(2.5, 2.5, 7));
  EXPECT_EQ(root.bound.lo, Vec3(-5, -5, 0));
  EXPECT_EQ(root.bound.hi, Vec3(12.5, 5, 15));
  EXPECT_EQ(expanded_size(t).objects, 2u);
  EXPECT_EQ(expanded_size(t).patches, 10u);
}

TEST_F(SceneTrees, ACycleNamesItsModelsAndLine) {
  EXPECT_EQ(error_of(camera + building +
                     "[models.a]\ninstances = [ { model = \"b\" } ]\n"
                     "[models.b]\ninstances = [\n  { model = \"building\" },\n  { model = \"a\" },\n]\n"
                     "[[instance]]\nmodel = \"a\"\n"),
            "16: a cycle among models: a -> b -> a (a model may not contain itself)");
  EXPECT_EQ(error_of(camera + "[models.self]\ninstances = [ { model = \"self\" } ]\n[[instance]]\nmodel = \"self\"\n"),
            "10: a cycle among models: self -> self (a model may not contain itself)");
}

TEST_F(SceneTrees, UndefinedNamesZeroScalesAndBadModelsAreErrors) {
  EXPECT_EQ(error_of(camera + building + "[[instance]]\nmodel = \"buildin\"\n"),
            "12: undefined model 'buildin' in [[instance]] number 1: the scene defines building");
  EXPECT_EQ(error_of(camera + building + "[[instance]]\nmodel = \"building\"\nscale = 0\n"),
            "13: scale must not be zero");
  EXPECT_EQ(error_of(camera + building + "[models.g]\ninstances = [ { model = \"building\", scale = 0.0 } ]\n" +
                     "[[instance]]\nmodel = \"g\"\n"),
            "12: scale must not be zero");
  EXPECT_EQ(error_of(camera + "[models.x]\nshade = 1\n[[instance]]\nmodel = \"x\"\n"),
            "9: [models.x] needs either 'patches' (a patch model) or 'instances' (a group)");
  EXPECT_EQ(error_of(camera + building + "[[instance]]\nmodell = \"building\"\n"),
            "12: unknown key 'modell' in [[instance]] number 1: expected one of model, rotate, scale, translate");
}

// A chain of models: level k instances level k + 1; the last one instances the building.
std::string chain(int length) {
  std::string text;
  for (int k = 0; k < length; ++k)
    text += "[models.m" + std::to_string(k) + "]\ninstances = [ { model = \"" +
            (k + 1 < length ? "m" + std::to_string(k + 1) : std::string("building")) + "\" } ]\n";
  return text + "[[instance]]\nmodel = \"m0\"\n";
}

TEST_F(SceneTrees, NestingIsBoundedAndAnyChainIsCheckedWithoutRecursion) {
  // The root, then m0 .. m30, then the building: 32 levels, the bound.
  EXPECT_EQ(expanded_size(*read(camera + building + chain(kMaxNesting - 1)).tree).objects, 1u);
  const std::string deep = error_of(camera + building + chain(kMaxNesting));
  EXPECT_NE(deep.find("nests 33 levels of instances, more than the bound of 32: the scene -> m0 -> m1"),
            std::string::npos)
      << deep;
  // Five thousand levels: an error, not a stack overflow.
  const std::string deeper = error_of(camera + building + chain(5000));
  EXPECT_NE(deeper.find("more than the bound of 32"), std::string::npos) << deeper;
}

// Worked out by hand (one band holds the whole picture, 512 pixels for 20 units):
//   root            visited, opened
//     pair          visited, opened (its bound reaches from x = -2.5 to 102.5)
//       building    visited, opened: its 5 patches subdivided
//       building    visited, pruned (x = 100: off the picture)
//     building      visited, pruned (x = -200)
//     building      visited, drawn coarse (scaled to 0.025 units: 0.64 pixels across)
TEST_F(SceneTrees, CountsOfASmallTreeAsWorkedOutByHand) {
  Scene s = read(camera + building +
                 "[models.pair]\ninstances = [\n  { model = \"building\" },\n"
                 "  { model = \"building\", translate = [100, 0, 0] },\n]\n"
                 "[[instance]]\nmodel = \"pair\"\n"
                 "[[instance]]\nmodel = \"building\"\ntranslate = [-200, 0, 0]\n"
                 "[[instance]]\nmodel = \"building\"\ntranslate = [5, 5, 0]\nscale = 0.005\n");
  const BandLayout one_band = BandLayout::single_band();
  const HierarchyCounts lod = render(s, one_band).stats.hierarchy;
  EXPECT_EQ(lod.visited, 6u);
  EXPECT_EQ(lod.pruned, 2u);
  EXPECT_EQ(lod.coarse, 1u);
  EXPECT_EQ(lod.opened, 1u);
  const JobResult coarse = render(s, one_band);
  EXPECT_EQ(coarse.stats.patches + coarse.stats.patches_culled, 6u);  // five of the building, one for the small one

  s.descent.lod = false;
  const JobResult full = render(s, one_band);
  EXPECT_EQ(full.stats.hierarchy.visited, 6u);
  EXPECT_EQ(full.stats.hierarchy.coarse, 0u);
  EXPECT_EQ(full.stats.hierarchy.opened, 2u);
  EXPECT_EQ(full.stats.patches + full.stats.patches_culled, 10u);
  // The working set: the root, the pair, the building (its 5 patches).
  EXPECT_EQ(full.working_set.models.size(), 3u);
  EXPECT_EQ(full.working_set.patches.size(), 5u);
  EXPECT_EQ(full.working_set.nodes.size(), 4u);  // root, pair, and the two buildings opened

  s.descent.prune = false;
  const HierarchyCounts all = render(s, one_band).stats.hierarchy;
  EXPECT_EQ(all.visited, 6u);
  EXPECT_EQ(all.pruned, 0u);
  EXPECT_EQ(all.opened, 4u);
}

// Cameras anywhere over, among and beside a small city, some with points behind the eye.
Camera random_camera(std::mt19937& rng) {
  std::uniform_real_distribution<Real> ground(-10, 50), height(1, 60), fov(15, 90);
  Camera c;
  // Each number drawn by itself: a call's arguments are evaluated in no set order, so compilers
  // would build other cameras from the same seed.
  c.eye.x = ground(rng), c.eye.y = ground(rng), c.eye.z = height(rng);
  c.look_at.x = ground(rng), c.look_at.y = ground(rng), c.look_at.z = 0;
  c.fov_degrees = fov(rng);
  return c;
}

void expect_same_picture(const JobResult& a, const JobResult& b, const std::string& what) {
  EXPECT_EQ(a.depth.near, b.depth.near) << what;
  EXPECT_EQ(a.depth.far, b.depth.far) << what;
  EXPECT_TRUE(a.film.intensity == b.film.intensity) << what;
  EXPECT_TRUE(a.film.depth == b.film.depth) << what;
}

// Three levels of blocks of turned and scaled buildings, and a teapot among them.
std::string small_city() {
  return "[light]\ndirection = [-1, -1.6, 2.2]\nambient = 0.1\n"
         "[models.building]\npatches = \"building.txt\"\nshade = 0.7\n"
         "[models.teapot]\npatches = \"teapot.txt\"\n"
         "[models.block]\ninstances = [\n"
         "  { model = \"building\", scale = 0.6 },\n"
         "  { model = \"building\", translate = [6, 0, 0], rotate = [0, 0, 30], scale = 0.5 },\n"
         "  { model = \"building\", translate = [0, 6, 0], rotate = [0, 0, -20], scale = 0.4 },\n"
         "  { model = \"teapot\", translate = [6, 6, 0], scale = 0.5 },\n]\n"
         "[models.quarter]\ninstances = [\n"
         "  { model = \"block\" },\n  { model = \"block\", translate = [14, 0, 0], rotate = [0, 0, 90] },\n"
         "  { model = \"block\", translate = [0, 14, 0], scale = 1.2 },\n]\n"
         "[[instance]]\nmodel = \"quarter\"\n"
         "[[instance]]\nmodel = \"quarter\"\ntranslate = [30, 0, 0]\nrotate = [0, 0, 180]\n"
         "[[object]]\npatches = \"building.txt\"\ntranslate = [20, 30, 0]\n";
}

TEST_F(SceneTrees, PruningNeverRemovesAVisiblePixelAndLodOffIsTheFlatLoop) {
  // No near or far: the range is chosen from the tree's control points, as the flat scene's are.
  Scene s = read("[camera]\n" + small_city());
  const BandLayout layout = BandLayout::utah();
  std::mt19937 rng(1976);
  std::uint64_t pruned = 0;
  for (int k = 0; k < 4; ++k) {
    s.camera = random_camera(rng);
    const std::string what = "camera " + std::to_string(k);
    s.descent = {.prune = true, .lod = false};
    const JobResult pruning = render(s, layout);
    pruned += pruning.stats.hierarchy.pruned;
    s.descent = {.prune = false, .lod = false};
    expect_same_picture(pruning, render(s, layout), what + ", pruning off");
    expect_same_picture(pruning, render(flattened(s), layout), what + ", the flat loop");
  }
  EXPECT_GT(pruned, 0u);  // the cameras did test pruning
}

// Thirty levels of four copies in one place: 4^30 buildings from a few lines. The descent stops
// at its work bound (here made small), says so, and does not hang; the depth range comes from
// the root's bound, not from a walk over 10^18 patches.
TEST_F(SceneTrees, ATreeOfExponentialSizeStopsAtTheWorkBound) {
  std::string text = camera + building;
  for (int k = 0; k < 30; ++k) {
    const std::string child = k + 1 < 30 ? "m" + std::to_string(k + 1) : std::string("building");
    text += "[models.m" + std::to_string(k) + "]\ninstances = [ { model = \"" + child + "\" }, { model = \"" + child +
            "\" }, { model = \"" + child + "\" }, { model = \"" + child + "\" } ]\n";
  }
  // Small (2.5 pixels across, above the coarse size) so that its copies subdivide quickly.
  Scene s = read(text + "[[instance]]\nmodel = \"m0\"\nscale = 0.02\n");
  s.near.reset();
  EXPECT_EQ(expanded_size(*s.tree).objects, std::uint64_t{1} << 60);
  s.descent.max_work_per_band = 2000;
  const JobResult job = render(s, BandLayout::utah());
  EXPECT_GT(job.stats.hierarchy.bounded, 0u);
  EXPECT_LE(job.stats.hierarchy.visited + job.stats.patches + job.stats.patches_culled, 4u * 2000u + 40u);
  EXPECT_TRUE(std::any_of(job.warnings.begin(), job.warnings.end(), [](const std::string& w) {
    return w.find("descent reached its work bound") != std::string::npos;
  }));
}

TEST_F(SceneTrees, AMillionInstancesAreReferences) {
  std::ofstream(dir / "city.toml") << city_scene_text(1000000, "teapot.txt", "building.txt");
  const Scene s = read_scene(dir / "city.toml");
  std::size_t entries = 0;
  for (const Model& m : s.tree->models) entries += m.instances.size();
  EXPECT_EQ(expanded_size(*s.tree).objects, 1000000u);
  EXPECT_LT(entries, 4u * (kCityMaxLevel + 1) + 4u);
  EXPECT_EQ(s.tree->patch_count, 32u + 5u);  // one teapot and one building, each held once
}

}  // namespace
}  // namespace fb76
