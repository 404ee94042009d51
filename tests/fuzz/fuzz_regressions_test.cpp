// The fuzz targets' findings (tests/fuzz/regressions/TARGET/, docs/robustness.md), replayed
// through the targets' own functions: each input must end as its target expects (an InputError
// or a FileError is caught there), with no other exception, crash or sanitizer report (the
// suite's AddressSanitizer leg), and in a bounded time (CTest's timeout).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_files.hpp"

namespace fb76 {
namespace {

using Target = int (*)(const std::uint8_t*, std::size_t);

std::vector<std::filesystem::path> findings(const char* target) {
  std::vector<std::filesystem::path> files;
  const auto dir = std::filesystem::path(FB76_SOURCE_DIR) / "tests/fuzz/regressions" / target;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  return files;
}

void replay(const char* target, Target run) {
  const auto files = findings(target);
  ASSERT_FALSE(files.empty()) << "no findings kept for " << target;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_NO_THROW(EXPECT_EQ(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0));
  }
}

TEST(FuzzRegressions, Scene) { replay("scene", fuzz::scene_input); }
TEST(FuzzRegressions, Patches) { replay("patches", fuzz::patches_input); }
TEST(FuzzRegressions, Dump) { replay("dump", fuzz::dump_input); }
TEST(FuzzRegressions, Render) { replay("render", fuzz::render_input); }

}  // namespace
}  // namespace fb76
