#include "renderer/toml_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "framebuffer/input_file.hpp"
#include "framebuffer/output_file.hpp"
#include "renderer/input_error.hpp"

namespace fb76 {

namespace {

// A scan of the text that knows only what nests: strings and comments are skipped, headers
// and keys counted by their dots, and each [ or { of a value one level below its key.
class NestingScan {
 public:
  NestingScan(std::string_view text, const std::filesystem::path& path) : s_(text), path_(path) {}

  void run() {
    while (i_ < s_.size()) step();
  }

 private:
  void step() {
    const char c = s_[i_];
    if (c == '\n') {
      ++line_, ++i_;
      if (open_.empty()) key_ = true, start_ = true, parts_ = 1;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++i_;
    } else if (c == '#') {
      while (i_ < s_.size() && s_[i_] != '\n') ++i_;
    } else if (c == '"' || c == '\'') {
      skip_string(c);
      start_ = false;
    } else if (start_ && c == '[') {
      header();
    } else {
      start_ = false;
      key_ ? key_char(c) : value_char(c);
      ++i_;
    }
  }

  // [a.b.c] or [[a.b]]: the table's depth is its parts (one more for an array of tables).
  void header() {
    int depth = 1;
    if (i_ + 1 < s_.size() && s_[i_ + 1] == '[') ++depth, ++i_;
    ++i_;
    while (i_ < s_.size() && s_[i_] != ']' && s_[i_] != '\n') {
      if (s_[i_] == '"' || s_[i_] == '\'') {
        skip_string(s_[i_]);
        continue;
      }
      if (s_[i_] == '.') check(++depth);
      ++i_;
    }
    table_ = depth;
    check(table_);
    start_ = false;
    key_ = false;  // the rest of the line is no key
  }

  void key_char(char c) {
    if (c == '.') {
      check(base() + ++parts_);
    } else if (c == '=') {
      value_ = base() + parts_;
      check(value_);
      key_ = false;
    }
  }

  void value_char(char c) {
    if (c == '[' || c == '{') {
      open_.push_back({c, value_ + 1});
      value_ = open_.back().depth;
      check(value_);
      if (c == '{') key_ = true, parts_ = 1;
    } else if ((c == ']' || c == '}') && !open_.empty()) {
      open_.pop_back();
      value_ = open_.empty() ? value_ : open_.back().depth;
    } else if (c == ',' && !open_.empty()) {
      value_ = open_.back().depth;
      if (open_.back().bracket == '{') key_ = true, parts_ = 1;
    }
  }

  int base() const { return open_.empty() ? table_ : open_.back().depth; }

  void skip_string(char quote) {
    const bool multi = s_.substr(i_, 3) == std::string(3, quote);
    i_ += multi ? 3 : 1;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        if (!multi) return;  // the parser reports the unterminated string; step() counts the line
        ++line_;
      }
      if (c == '\\' && quote == '"') {
        if (i_ + 1 < s_.size() && s_[i_ + 1] == '\n') ++line_;  // a line-ending backslash
        i_ += 2;
        continue;
      }
      if (c == quote && (!multi || s_.substr(i_, 3) == std::string(3, quote))) {
        i_ += multi ? 3 : 1;
        return;
      }
      ++i_;
    }
  }

  void check(int depth) const {
    if (depth > kMaxTomlNesting)
      throw InputError(path_, line_,
                       "tables, dotted keys, inline tables and arrays nest more than " +
                           std::to_string(kMaxTomlNesting) + " levels deep here: fb76's files need no more than 4");
  }

  struct Open {
    char bracket;
    int depth;
  };

  std::string_view s_;
  const std::filesystem::path& path_;
  std::size_t i_ = 0;
  int line_ = 1;
  bool start_ = true;   // nothing yet on this line but blanks
  bool key_ = true;     // reading a key (a statement's, or an inline table's)
  int parts_ = 1;       // of the key being read
  int table_ = 0;       // depth of the current [table]
  int value_ = 0;       // depth of the value being read
  std::vector<Open> open_;
};

}  // namespace

void check_toml_nesting(std::string_view text, const std::filesystem::path& path) {
  NestingScan(text, path).run();
}

toml::table read_toml_file(const std::filesystem::path& path) {
  check_input_file(path);
  std::ifstream file(path, std::ios::binary);
  if (!file) throw FileError(path.string() + ": cannot read: " + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  if (file.bad()) throw FileError(path.string() + ": cannot read: " + std::strerror(errno));
  check_toml_nesting(text, path);
  try {
    return toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<int>(e.source().begin.line), std::string(e.description()));
  }
}

}  // namespace fb76
