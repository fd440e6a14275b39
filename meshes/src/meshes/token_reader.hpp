#pragma once
/// \file
/// Whitespace-separated tokens of a text file, each with its line number, for the tet-mesh
/// readers: every error names the file and the line.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ressort::meshes::detail {

/// Reads a whole text file and hands out its tokens in order.
class TokenReader {
 public:
  /// Reads `file` (after check_readable). Text from `comment` to the end of a line is skipped
  /// ('\0': no comments). Throws MeshError if the file cannot be read.
  TokenReader(const std::filesystem::path& file, char comment);

  /// How messages call the file.
  const std::string& name() const { return name_; }
  /// True when every token has been read.
  bool done() const { return pos_ >= tokens_.size(); }
  /// The next token without consuming it ("" at the end).
  std::string_view peek() const { return done() ? std::string_view() : tokens_[pos_].text; }
  /// The line of the next token (the last line at the end), from 1.
  std::size_t line() const;
  /// The next token; fails with "ends early, expected <what>" at the end of the file.
  std::string_view next(std::string_view what);
  /// The next token as a finite number.
  double real(std::string_view what);
  /// The next token as an integer in [min, max].
  long long integer(std::string_view what, long long min, long long max);
  /// The number of tokens not read yet.
  std::size_t remaining() const { return tokens_.size() - pos_; }
  /// The next token as a count of items of at least `tokens_per_item` tokens each: an integer
  /// from 0 that the tokens left can hold, so a wrong count fails here, before any allocation.
  long long count(std::string_view what, std::size_t tokens_per_item);
  /// The tokens left on the line of the next token, consumed.
  std::vector<std::string_view> rest_of_line();
  /// The whole text of line `line` (from 1), for headers that are not tokens.
  std::string_view line_text(std::size_t line) const;
  /// Skips every token on lines up to and including `line`.
  void skip_to_after_line(std::size_t line);
  /// Throws MeshError "<name>:<line of the next token>: <problem> (<fix>)".
  [[noreturn]] void fail(std::string_view problem, std::string_view fix = {}) const;

 private:
  struct Token {
    std::string_view text;
    std::size_t line;
  };
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

/// Parses `token` as an integer; false if it is not one.
bool parse_integer(std::string_view token, long long& value);

}  // namespace ressort::meshes::detail
