#include "renderer/newell_format.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>

#include "framebuffer/input_file.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"

namespace fb76 {

namespace {

// The content lines of the file (comments and blank lines dropped), with their line numbers.
class LineSource {
 public:
  explicit LineSource(const std::filesystem::path& path) : path_(path), file_(checked(path)) {
    if (!file_) throw InputError(path, 0, std::string("cannot read: ") + std::strerror(errno));
  }

  // The next content line split into words; throws at the end of the file.
  std::vector<std::string_view> next(const std::string& expected) {
    while (std::getline(file_, text_)) {
      ++line_;
      auto words = split(text_);
      if (!words.empty() && words.front().front() != '#') return words;
    }
    throw InputError(path_, line_, "unexpected end of file: expected " + expected);
  }

  void expect_end() {
    while (std::getline(file_, text_)) {
      ++line_;
      auto words = split(text_);
      if (!words.empty() && words.front().front() != '#')
        throw InputError(path_, line_, "unexpected content after the last vertex");
    }
  }

  int line() const { return line_; }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, line_, what); }

 private:
  static const std::filesystem::path& checked(const std::filesystem::path& path) {
    check_input_file(path);
    return path;
  }

  static std::vector<std::string_view> split(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
      if (j > i) words.push_back(s.substr(i, j - i));
      i = j;
    }
    return words;
  }

  std::filesystem::path path_;
  std::ifstream file_;
  std::string text_;
  int line_ = 0;
};

long parse_integer(LineSource& src, std::string_view word, const std::string& what) {
  long value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size())
    src.fail("expected " + what + ", found '" + std::string(word) + "'");
  return value;
}

Real parse_coordinate(LineSource& src, std::string_view word) {
  double value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size())
    src.fail("expected a coordinate (a decimal number), found '" + std::string(word) + "'");
  if (!std::isfinite(value)) src.fail("coordinate '" + std::string(word) + "' is not finite");
  return value;
}

long read_count(LineSource& src, const std::string& what, long limit) {
  const auto words = src.next("the number of " + what);
  if (words.size() != 1) src.fail("expected the number of " + what + " alone on its line");
  const long n = parse_integer(src, words[0], "the number of " + what);
  if (n < 1 || n > limit)
    src.fail("the number of " + what + " must be 1 to " + std::to_string(limit) + ", not " +
             std::to_string(n));
  return n;
}

}  // namespace

std::vector<BezierPatch> read_newell_patches(const std::filesystem::path& path) {
  constexpr long kMaxCount = 1'000'000;
  LineSource src(path);

  // The lists grow with the lines read, not with the counts claimed: a short file that claims a
  // million patches costs no more memory than its lines.
  const long patch_count = read_count(src, "patches", kMaxCount);
  std::vector<std::array<long, 16>> indices;
  // Indices are checked once the vertex count is known, so remember where each patch line was.
  std::vector<int> index_lines;
  for (long p = 0; p < patch_count; ++p) {
    const auto words = src.next("a patch line of 16 vertex indices");
    index_lines.push_back(src.line());
    if (words.size() != 16)
      src.fail("expected 16 vertex indices on a patch line, found " + std::to_string(words.size()));
    auto& patch = indices.emplace_back();
    for (int k = 0; k < 16; ++k) patch[k] = parse_integer(src, words[k], "a vertex index");
  }

  const long vertex_count = read_count(src, "vertices", kMaxCount);
  std::vector<Vec3> vertices;
  for (long n = 0; n < vertex_count; ++n) {
    const auto words = src.next("a vertex line 'x y z'");
    if (words.size() != 3)
      src.fail("expected 3 coordinates 'x y z' on a vertex line, found " +
               std::to_string(words.size()));
    vertices.emplace_back(parse_coordinate(src, words[0]), parse_coordinate(src, words[1]),
                          parse_coordinate(src, words[2]));
  }
  src.expect_end();

  std::vector<BezierPatch> patches(indices.size());
  for (std::size_t p = 0; p < indices.size(); ++p) {
    for (int k = 0; k < 16; ++k) {
      const long index = indices[p][k];
      if (index < 1 || index > vertex_count)
        throw InputError(path, index_lines[p],
                         "patch " + std::to_string(p + 1) + " names vertex " + std::to_string(index) +
                             ": expected an index from 1 to " + std::to_string(vertex_count));
      patches[p].p[k] = vertices[static_cast<std::size_t>(index - 1)];
    }
  }
  return patches;
}

void write_newell_patches(const std::filesystem::path& path, const std::vector<BezierPatch>& patches,
                          const std::string& comment) {
  OutputFile out(path);
  {
    std::ofstream file(out.temporary());
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) file << "# " << line << '\n';
    file << patches.size() << '\n';
    for (std::size_t p = 0; p < patches.size(); ++p)
      for (int k = 0; k < 16; ++k) file << 16 * p + k + 1 << (k < 15 ? ' ' : '\n');
    file << 16 * patches.size() << '\n' << std::setprecision(17);
    for (const BezierPatch& patch : patches)
      for (const Vec3& v : patch.p) file << v.x << ' ' << v.y << ' ' << v.z << '\n';
    if (!file) throw FileError(path.string() + ": cannot write");
  }
  out.commit();
}

}  // namespace fb76
