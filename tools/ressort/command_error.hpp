#pragma once
// The one way a command reports a refused input or a failed run: a single line on stderr and
// the exit code it returns (README.md, "Conventions": one message that says what and how to fix
// it; exit 2 for bad input).

#include <iostream>
#include <string>

namespace ressort::cli {

/// Prints "ressort: error: <message>" on stderr; returns `code`, the command's exit code.
inline int error(int code, const std::string& message) {
  std::cerr << "ressort: error: " << message << '\n';
  return code;
}

}  // namespace ressort::cli
