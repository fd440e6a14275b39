#pragma once
// Shared by the scene tests: the message a bad scene file gets, and the table row of a bad-input
// case made by replacing text in a good scene.

#include <filesystem>
#include <string>
#include <vector>

#include "ressort/scene/scene_loader.hpp"

namespace scene_test {

/// The message load_scene throws, or "(loaded)" if it does not throw.
inline std::string load_error(const std::filesystem::path& file,
                              const std::vector<std::string>& overrides = {}) {
  try {
    ressort::scene::load_scene(file, overrides);
  } catch (const ressort::scene::SceneError& e) {
    return e.what();
  }
  return "(loaded)";
}

/// A bad input made from a good scene by one textual replacement, and the message it must get.
struct BadCase {
  const char* name;     ///< test name and file stem
  const char* from;     ///< text of the base scene to replace
  const char* to;       ///< replacement
  const char* message;  ///< expected what(), exactly
};

}  // namespace scene_test
