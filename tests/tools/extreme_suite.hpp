#pragma once
// The stiff and extreme suite (compare/scenes/extreme/) for the tests that run the command over it:
// its scene files, and the check that an output holds no NaN or Inf.
#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace ressort_cli_test {

inline std::vector<fs::path> extreme_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(scenes_dir / "extreme")) {
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

// NaN or Inf as a word, in any case and spelling printf or JSON writers use ("nan", "-inf",
// "Infinity"): a word, so that a key like "run_info" does not count.
inline void expect_no_nan_or_inf(const fs::path& file) {
  const std::string text = read_text(file);
  ASSERT_FALSE(text.empty()) << file;
  static const std::regex bad(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(text, m, bad)) << file << ": " << m.str();
}

}  // namespace ressort_cli_test
