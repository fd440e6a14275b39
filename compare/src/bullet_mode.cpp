#include "ressort/compare/bullet_mode.hpp"

#include <array>

namespace ressort::compare {

namespace {
constexpr std::array<BulletMode, 3> kModes = {BulletMode::deformable_implicit,
                                              BulletMode::deformable_explicit, BulletMode::classic};
}  // namespace

std::string_view bullet_mode_name(BulletMode mode) {
  switch (mode) {
    case BulletMode::deformable_implicit:
      return "deformable-implicit";
    case BulletMode::deformable_explicit:
      return "deformable-explicit";
    case BulletMode::classic:
      return "classic";
  }
  return "?";
}

std::optional<BulletMode> bullet_mode_from_name(std::string_view name) {
  for (BulletMode m : kModes)
    if (bullet_mode_name(m) == name) return m;
  return std::nullopt;
}

std::span<const BulletMode> all_bullet_modes() { return kModes; }

}  // namespace ressort::compare
