#include "ressort/compare/gnuplot.hpp"

#include <cstdlib>
#include <fstream>

#include "ressort/compare/output_file.hpp"
#include "text.hpp"

namespace ressort::compare {

namespace fs = std::filesystem;

namespace {

/// A gnuplot string literal: single quotes, doubled inside.
std::string gp_string(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

/// A shell word: single quotes, with ' written as '\''.
std::string sh_word(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

}  // namespace

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::string run_gnuplot(const fs::path& dir, const fs::path& script,
                        const std::vector<std::pair<std::string, std::string>>& strings,
                        const std::vector<std::pair<std::string, int>>& ints) {
  if (!fs::exists(script)) return "gnuplot script " + script.string() + " not found";
  std::string driver;
  for (const auto& [name, value] : strings) driver += name + " = " + gp_string(value) + "\n";
  for (const auto& [name, value] : ints) driver += name + " = " + std::to_string(value) + "\n";
  driver += "load " + gp_string(script.string()) + "\n";
  const fs::path driver_path = dir / (".plot_" + script.stem().string() + ".gp");
  write_file_atomically(driver_path, driver);
  const fs::path log_path = dir / (".plot_" + script.stem().string() + ".log");
  const std::string command =
      "gnuplot " + sh_word(driver_path.string()) + " > " + sh_word(log_path.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  std::string error;
  if (status != 0) {
    std::ifstream log(log_path);
    std::string line, last;
    while (std::getline(log, line))
      if (!line.empty()) last = line;
    error = detail::format("gnuplot failed on %s (exit status %d)%s",
                           script.filename().string().c_str(), status,
                           last.empty() ? "" : (": " + last).c_str());
  }
  std::error_code ec;
  fs::remove(driver_path, ec);
  fs::remove(log_path, ec);
  return error;
}

}  // namespace ressort::compare
