#include "emu/scene_inputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

bool holds(const std::vector<std::filesystem::path>& files, const std::filesystem::path& file) {
  return std::any_of(files.begin(), files.end(),
                     [&](const std::filesystem::path& f) { return std::filesystem::equivalent(f, file); });
}

TEST(SceneInputs, AreThePatchesTexturesAndEnvironmentTheSceneReads) {
  const auto fig2 = scene_inputs(test::fixture("scenes/fig2-grid.toml"));
  EXPECT_EQ(fig2.size(), 2u);
  EXPECT_TRUE(holds(fig2, test::fixture("newell-teapot.txt")));
  EXPECT_TRUE(holds(fig2, test::fixture("textures/grid.png")));
  const auto fig8 = scene_inputs(test::fixture("scenes/fig8-reflection.toml"));
  EXPECT_TRUE(holds(fig8, test::fixture("textures/room.png")));
}

TEST(SceneInputs, IgnoreStringsThatNameNoFileAndAMalformedScene) {
  test::TempDir dir;
  std::ofstream(dir / "s.toml") << "[camera]\nprojection = \"perspective\"\n[[object]]\npatches = \"none.txt\"\n";
  EXPECT_TRUE(scene_inputs(dir / "s.toml").empty());
  std::ofstream(dir / "bad.toml") << "[camera\n";
  EXPECT_TRUE(scene_inputs(dir / "bad.toml").empty());
}

// Before the nesting bound this crashed in toml++ (exit 139) before the scene reader could
// report it; now it is refused like any malformed scene.
TEST(SceneInputs, ASceneNestedAHundredThousandDeepIsMalformedNotACrash) {
  test::TempDir dir;
  std::ofstream file(dir / "deep.toml");
  file << "x";
  for (int k = 0; k < 100000; ++k) file << ".x";
  file << " = \"s.toml\"\n";
  file.close();
  std::ofstream(dir / "s.toml") << "";
  EXPECT_TRUE(scene_inputs(dir / "deep.toml").empty());
}

}  // namespace
}  // namespace fb76
