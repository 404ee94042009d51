#include "renderer/scene_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framebuffer/output_file.hpp"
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
            "5: unknown key 'lights' in the scene: expected one of camera, environment, instance, light, models, object, render");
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
  EXPECT_EQ(error_of(camera), "1: no [[object]] or [[instance]]: a scene needs at least one object");
  EXPECT_EQ(error_of(camera + "[[object]]\nshade = 0.5\n"), "3: [[object]] number 1 needs 'patches', the patch file");
  EXPECT_EQ(error_of(camera + "eye = [1, 2, 3]\n"), "3: Error while parsing key-value pair: cannot redefine existing array 'eye'");
}

TEST_F(SceneErrors, TomlSyntaxErrorNamesTheLine) {
  const std::string e = error_of(camera + "fov = = 3\n" + object);
  EXPECT_EQ(e.substr(0, 3), "3: ") << e;
}

TEST_F(SceneErrors, ABrokenPatchFileIsNamedWithTheSceneLineThatNamesIt) {
  std::ofstream(dir / "broken.txt") << "2\n1 2\n";
  EXPECT_EQ(error_of(camera + "[[object]]\nshade = 0.5\npatches = \"broken.txt\"\n"),
            "5: the patch file of [[object]] number 1: " + (dir / "broken.txt").string() +
                ":2: expected 16 vertex indices on a patch line, found 2");
}

TEST_F(SceneErrors, AFolderOrADeviceAsAnInputSaysWhatItIs) {
  std::filesystem::create_directory(dir / "folder");
  EXPECT_EQ(error_of(camera + "[[object]]\npatches = \"folder\"\n"),
            "4: the patch file of [[object]] number 1: " + (dir / "folder").string() + ": is a directory, not a file");
  EXPECT_EQ(error_of(camera + object + "[object.texture]\nfile = \"/dev/zero\"\n"),
            "6: texture /dev/zero: is not a regular file but a device: fb76 reads only files");
  EXPECT_EQ(error_of(camera + object + "[environment]\nfile = \"folder\"\n"),
            "6: environment " + (dir / "folder").string() + ": is a directory, not a file");
}

TEST_F(SceneErrors, ANulInAFileNameIsRefusedNotCutShort) {
  // teapot.txt exists: cut at the NUL, the name would read it.
  EXPECT_EQ(error_of(camera + "[[object]]\npatches = \"teapot.txt\\u0000.bak\"\n"),
            "4: the patch file of [[object]] number 1: " + (dir / "teapot.txt").string() +
                "\\0.bak: the file name holds a NUL character (\\0), which no file name can: correct the name");
}

TEST_F(SceneErrors, LimitsAreWrittenAsAReaderWritesThem) {
  EXPECT_EQ(error_of(camera + "height = 0\n" + object), "3: 'height' in [camera] must be from 1e-9 to 1e30");
  EXPECT_EQ(error_of(camera + "near = 1e31\n" + object), "3: 'near' in [camera] must be from -1e30 to 1e30");
  EXPECT_EQ(error_of(camera + object + "exponent = 2e6\n"), "5: 'exponent' in [[object]] number 1 must be from 0 to 1e6");
}

// A fuzz finding (exit 139 before): toml++ builds a table of 100,000 levels and overflows the
// stack; the reader refuses it first.
TEST_F(SceneErrors, TablesNestedAHundredThousandDeepAreRefusedWithTheLine) {
  std::string header = "[a";
  for (int k = 1; k < 100000; ++k) header += ".a";
  EXPECT_EQ(error_of(camera + object + header + "]\n"),
            "5: tables, dotted keys, inline tables and arrays nest more than 64 levels deep here: fb76's files "
            "need no more than 4");
}

TEST(SceneReader, AMissingSceneFileIsAnErrorNamingIt) {
  try {
    read_scene("no/such/scene.toml");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_STREQ(e.what(), "no/such/scene.toml: cannot read: No such file or directory");
  }
}

}  // namespace
}  // namespace fb76
