#include "renderer/scene_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "renderer/input_error.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

TEST(SceneReader, ReadsThePlainTeapot) {
  const Scene s = read_scene(test::fixture("scenes/teapot.toml"));
  EXPECT_EQ(s.camera.projection, Projection::perspective);
  EXPECT_DOUBLE_EQ(s.camera.fov_degrees, 30);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].patches.size(), 32u);
  EXPECT_NEAR(glm::length(s.light.direction), 1, 1e-12);
  EXPECT_FALSE(s.near.has_value());
}

class SceneErrors : public ::testing::Test {
 protected:
  SceneErrors() {
    std::filesystem::copy_file(test::fixture("newell-teapot.txt"), dir / "teapot.txt");
  }

  // The error for a scene whose text is `body`, without the file name in front.
  std::string error_of(const std::string& body) {
    const auto path = dir / "scene.toml";
    std::ofstream(path) << body;
    try {
      read_scene(path);
    } catch (const InputError& e) {
      const std::string what = e.what();
      const std::string prefix = path.string() + ":";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(prefix.size());
    }
    ADD_FAILURE() << "no error for:\n" << body;
    return "";
  }

  test::TempDir dir;
  const std::string camera = "[camera]\neye = [0, -10, 0]\n";
  const std::string object = "[[object]]\npatches = \"teapot.txt\"\n";
};

TEST_F(SceneErrors, ValidMinimalScene) {
  std::ofstream(dir / "ok.toml") << camera << object;
  const Scene s = read_scene(dir / "ok.toml");
  EXPECT_EQ(s.objects[0].patches.size(), 32u);
}

TEST_F(SceneErrors, UnknownKeysNameTheLineAndTheValidKeys) {
  EXPECT_EQ(error_of(camera + "fvo = 30\n" + object),
            "3: unknown key 'fvo' in [camera]: expected one of eye, far, fov, height, look_at, near, "
            "projection, up");
  EXPECT_EQ(error_of(camera + object + "colour = 1\n"),
            "5: unknown key 'colour' in [[object]] number 1: expected one of exponent, glossiness, "
            "patches, reflectivity, rotate, scale, shade, texture, translate");
  EXPECT_EQ(error_of(camera + object + "[lights]\n"),
            "5: unknown key 'lights' in the scene: expected one of camera, environment, light, object, render");
}

TEST_F(SceneErrors, WrongTypesAndRangesNameTheLine) {
  EXPECT_EQ(error_of(camera + "fov = \"wide\"\n" + object), "3: 'fov' in [camera] must be a number");
  EXPECT_EQ(error_of("[camera]\neye = [0, -10]\n" + object),
            "2: 'eye' in [camera] must be an array of 3 numbers [x, y, z]");
  EXPECT_EQ(error_of("[camera]\neye = [0, \"a\", 1]\n" + object), "2: 'eye' in [camera] must be a number");
  EXPECT_EQ(error_of(camera + "fov = 200\n" + object), "3: 'fov' in [camera] must be from 0.01 to 179");
  EXPECT_EQ(error_of(camera + "fov = nan\n" + object), "3: 'fov' in [camera] must be finite");
  EXPECT_EQ(error_of(camera + object + "shade = 1.5\n"), "5: 'shade' in [[object]] number 1 must be from 0 to 1");
  EXPECT_EQ(error_of(camera + object + "scale = 0\n"), "5: scale must not be zero");
  EXPECT_EQ(error_of(camera + "projection = \"fisheye\"\n" + object),
            "3: unknown projection 'fisheye': expected \"perspective\" or \"orthographic\"");
  EXPECT_EQ(error_of(camera + "up = [0, 1, 0]\n" + object), "3: up must not be parallel to the view direction");
  EXPECT_EQ(error_of(camera + "[light]\ndirection = [0, 0, 0]\n" + object), "4: light direction must not be zero");
}

TEST_F(SceneErrors, StructuralErrors) {
  EXPECT_EQ(error_of(object), "1: missing table [camera]");
  EXPECT_EQ(error_of(camera), "1: no [[object]]: a scene needs at least one object");
  EXPECT_EQ(error_of(camera + "[[object]]\nshade = 0.5\n"), "3: [[object]] number 1 needs 'patches', the patch file");
  EXPECT_EQ(error_of(camera + "eye = [1, 2, 3]\n"), "3: Error while parsing key-value pair: cannot redefine existing array 'eye'");
}

TEST_F(SceneErrors, TomlSyntaxErrorNamesTheLine) {
  const std::string e = error_of(camera + "fov = = 3\n" + object);
  EXPECT_EQ(e.substr(0, 3), "3: ") << e;
}

TEST_F(SceneErrors, ABrokenPatchFileIsNamedItself) {
  std::ofstream(dir / "broken.txt") << "2\n1 2\n";
  try {
    std::ofstream(dir / "scene.toml") << camera << "[[object]]\npatches = \"broken.txt\"\n";
    read_scene(dir / "scene.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "broken.txt").string() +
                                         ":2: expected 16 vertex indices on a patch line, found 2");
  }
}

TEST(SceneReader, MissingSceneFileIsAnError) {
  EXPECT_THROW(read_scene("no/such/scene.toml"), InputError);
}

}  // namespace
}  // namespace fb76
