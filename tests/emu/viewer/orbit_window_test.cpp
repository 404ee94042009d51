// The orbit in a real window (ctest runs this binary on an X server of its own, Mesa llvmpipe):
// a scripted orbit of N steps gives N distinct pictures, each equal to `fb76 render` of the
// camera it prints, the window's own pixels show the last of them, and it reports a rate.
// The rate is only checked to be a number above 0: speed is measured in benchmarks, not here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "emu/viewer/viewport.hpp"
#include "support/display.hpp"
#include "support/picture_file.hpp"
#include "support/program.hpp"
#include "support/scenes.hpp"
#include "support/temp_dir.hpp"

namespace fb76 {
namespace {

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> bytes;
  bool operator==(const Picture&) const = default;
};

Picture read_picture(const std::filesystem::path& path) {
  Picture p;
  try {
    const test::PictureFile file = test::read_picture_file(path);
    p.width = file.layout.width, p.height = file.layout.height, p.channels = file.layout.channels;
    p.bytes = file.integers<std::uint8_t>();
  } catch (const ImageLibraryError& e) {
    ADD_FAILURE() << "cannot read " << path << ": " << e.what();
  }
  return p;
}

struct Step {
  std::string pose;
  std::filesystem::path picture;
};

// "orbit K: --orbit-pose POSE PATH" lines, in order.
std::vector<Step> steps_printed(const std::string& output) {
  std::vector<Step> steps;
  const std::regex line(R"(orbit (\d+): --orbit-pose (\S+) (\S+))");
  for (std::sregex_iterator it(output.begin(), output.end(), line), end; it != end; ++it) {
    EXPECT_EQ(std::stoul((*it)[1]), steps.size());
    steps.push_back({(*it)[2], std::string((*it)[3])});
  }
  return steps;
}

class OrbitWindow : public ::testing::Test {
 protected:
  void SetUp() override { test::require_display(); }
  static std::string scene() { return test::fixture("scenes/teapot.toml").string(); }
  test::TempDir dir;
};

TEST_F(OrbitWindow, AScriptedOrbitGivesDistinctPicturesEachThoseOfFb76Render) {
  constexpr int kSteps = 4;
  const auto shot = dir / "orbit-window.png";
  const test::ProgramRun r = test::run_fb76("view " + scene() + " --orbit --orbit-steps " + std::to_string(kSteps) +
                                            " --orbit-step 35,6 --orbit-pose -20,0,1.1 --orbit-out " + dir.path().string() +
                                            " --no-panel --zoom 1 --window 600x600 --screenshot " + shot.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<Step> steps = steps_printed(r.output);
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(kSteps)) << r.output;
  EXPECT_EQ(steps[0].pose, "-20,0,1.1000000000000001");  // the start, as --orbit-pose reads it back
  std::vector<Picture> pictures;
  for (int k = 0; k < kSteps; ++k) {
    const Step& step = steps[static_cast<std::size_t>(k)];
    pictures.push_back(read_picture(step.picture));
    const auto rendered = dir / ("render-" + std::to_string(k) + ".png");
    const test::ProgramRun render =
        test::run_fb76("render " + scene() + " --orbit-pose " + step.pose + " -o " + rendered.string());
    ASSERT_EQ(render.status, 0) << render.output;
    EXPECT_TRUE(pictures.back() == read_picture(rendered)) << "step " << k << ": not the picture of " << step.pose;
    for (int j = 0; j < k; ++j) EXPECT_FALSE(pictures[static_cast<std::size_t>(j)] == pictures.back()) << j << " and " << k;
  }

  // The rate: a positive number of pictures a second.
  std::smatch rate;
  ASSERT_TRUE(std::regex_search(r.output, rate, std::regex(R"(orbit: 4 pictures in [0-9.]+ s: ([0-9.]+) pictures per second)")))
      << r.output;
  EXPECT_GT(std::stod(rate[1]), 0);

  // The window's own pixels: the last picture, grey, where the viewport puts it at 1:1.
  const Picture window = read_picture(shot), last = pictures.back();
  ASSERT_EQ(window.channels, 3);
  ASSERT_EQ(last.channels, 1);
  const Placement p = place_image({window.width, window.height, window.width, window.height, 0}, last.width,
                                  last.height, 1, 0, 0);
  int mismatches = 0;
  for (int y = 0; y < last.height; ++y)
    for (int x = 0; x < last.width; ++x) {
      const std::uint8_t want = last.bytes[static_cast<std::size_t>(y) * last.width + x];
      const std::size_t at = 3 * (static_cast<std::size_t>(y + p.y0) * window.width + (x + p.x0));
      if (window.bytes[at] != want || window.bytes[at + 1] != want || window.bytes[at + 2] != want) ++mismatches;
    }
  EXPECT_EQ(mismatches, 0);
}

TEST_F(OrbitWindow, RefusesBadOrbitOptions) {
  const auto dump = dir / "m.fb";
  std::ofstream(dump.string()) << std::string(262144, '\0');
  const std::pair<std::string, std::string> cases[] = {
      {"--orbit --orbit-steps 0", "--orbit-steps: Value 0 not in range 1 to 1000000"},
      {"--orbit --orbit-steps many", "--orbit-steps"},
      {"--orbit --orbit-pose 30,up", "--orbit-pose 30,up: expected AZIMUTH,ELEVATION[,DISTANCE]"},
      {"--orbit --orbit-pose 30,10,0", "--orbit-pose 30,10,0: expected AZIMUTH,ELEVATION[,DISTANCE]"},
      {"--orbit --orbit-steps 3 --orbit-step x", "--orbit-step x: expected AZIMUTH[,ELEVATION]"},
      {"--orbit --orbit-steps 3 --orbit-out " + (dir / "none").string(), "--orbit-out"},
      {"--orbit-steps 3", "--orbit-steps requires --orbit"},
      {"--orbit --watch 0400000", "--watch does not apply to --orbit"},
      {"--orbit --paused", "--paused does not apply to --orbit"},
      {"--orbit --threads 0", "--threads"},
      {"--orbit --screenshot " + (dir / "s.png").string(), "add --orbit-steps N"},
  };
  for (const auto& [args, message] : cases) {
    const test::ProgramRun r = test::run_fb76("view " + scene() + " " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  const test::ProgramRun image = test::run_fb76("view " + dump.string() + " --orbit --layout utah");
  EXPECT_EQ(image.status, 2) << image.output;
  EXPECT_NE(image.output.find("--orbit needs a scene"), std::string::npos) << image.output;
  const test::ProgramRun render = test::run_fb76("render " + scene() + " --orbit-pose 1 -o " + (dir / "r.png").string());
  EXPECT_EQ(render.status, 2) << render.output;
  EXPECT_NE(render.output.find("--orbit-pose 1: expected AZIMUTH,ELEVATION[,DISTANCE]"), std::string::npos) << render.output;
}

}  // namespace
}  // namespace fb76
