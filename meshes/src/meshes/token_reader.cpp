#include "meshes/token_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"

namespace ressort::meshes::detail {

TokenReader::TokenReader(const std::filesystem::path& file, char comment)
    : name_(display_name(file)) {
  check_readable(file);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text_ = buffer.str();

  std::size_t line = 1;
  line_starts_.push_back(0);
  bool in_comment = false;
  std::size_t start = std::string::npos;
  const auto flush = [&](std::size_t end) {
    if (start != std::string::npos) {
      tokens_.push_back({std::string_view(text_).substr(start, end - start), line});
      start = std::string::npos;
    }
  };
  for (std::size_t i = 0; i < text_.size(); ++i) {
    const char c = text_[i];
    if (c == '\n') {
      flush(i);
      in_comment = false;
      ++line;
      line_starts_.push_back(i + 1);
    } else if (in_comment) {
      continue;
    } else if (comment != '\0' && c == comment) {
      flush(i);
      in_comment = true;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      flush(i);
    } else if (start == std::string::npos) {
      start = i;
    }
  }
  flush(text_.size());
}

std::size_t TokenReader::line() const {
  if (!done()) return tokens_[pos_].line;
  return tokens_.empty() ? 1 : tokens_.back().line;
}

void TokenReader::fail(std::string_view problem, std::string_view fix) const {
  detail::fail(name_, line(), problem, fix);
}

std::string_view TokenReader::next(std::string_view what) {
  if (done()) fail("ends early, expected " + std::string(what), "the file is truncated");
  return tokens_[pos_++].text;
}

double TokenReader::real(std::string_view what) {
  const std::size_t at = line();
  const std::string token(next(what));
  if (token.size() > max_number_chars) {
    detail::fail(name_, at,
                 std::string(what) + " is " + std::to_string(token.size()) + " characters long: '" +
                     excerpt(token) + "'",
                 "a number has at most 64 characters");
  }
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size()) {
    detail::fail(name_, at, "expected " + std::string(what) + ", got '" + excerpt(token) + "'");
  }
  if (!std::isfinite(value)) {
    detail::fail(name_, at,
                 std::string(what) + " is not a finite number, got '" + excerpt(token) + "'",
                 "give finite coordinates");
  }
  return value;
}

bool parse_integer(std::string_view token, long long& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

long long TokenReader::integer(std::string_view what, long long min, long long max) {
  const std::size_t at = line();
  const std::string_view token = next(what);
  long long value = 0;
  if (!parse_integer(token, value)) {
    detail::fail(name_, at,
                 "expected " + std::string(what) + " (an integer), got '" + excerpt(token) + "'");
  }
  if (value < min || value > max) {
    detail::fail(name_, at,
                 std::string(what) + " " + std::to_string(value) + " is out of range [" +
                     std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

long long TokenReader::count(std::string_view what, std::size_t tokens_per_item) {
  const std::size_t at = line();
  const long long value = integer(what, 0, std::numeric_limits<int>::max());
  const std::size_t room = remaining() / std::max<std::size_t>(tokens_per_item, 1);
  if (static_cast<std::size_t>(value) > room) {
    detail::fail(name_, at,
                 std::string(what) + " is " + std::to_string(value) +
                     ", but the rest of the file holds at most " + std::to_string(room),
                 "the file is truncated or the count is wrong");
  }
  return value;
}

std::vector<std::string_view> TokenReader::rest_of_line() {
  std::vector<std::string_view> out;
  if (done()) return out;
  const std::size_t at = tokens_[pos_].line;
  while (!done() && tokens_[pos_].line == at) out.push_back(tokens_[pos_++].text);
  return out;
}

std::string_view TokenReader::line_text(std::size_t line) const {
  if (line == 0 || line > line_starts_.size()) return {};
  const std::size_t start = line_starts_[line - 1];
  const std::size_t end = line < line_starts_.size() ? line_starts_[line] : text_.size();
  std::string_view text = std::string_view(text_).substr(start, end - start);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

void TokenReader::skip_to_after_line(std::size_t line) {
  while (!done() && tokens_[pos_].line <= line) ++pos_;
}

}  // namespace ressort::meshes::detail
