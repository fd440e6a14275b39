#pragma once
// Bodies that collide must start apart: none may start with its surface inside another's
// (engine/README.md §8.6).

#include <string_view>

#include "json_node.hpp"
#include "ressort/scene/scene.hpp"

namespace ressort::scene::detail {

/// Refuses (in `file`, at `bodies`/a, the list's element of the body inside) a scene in which a
/// surface vertex of body a starts inside the closed surface of a body b it collides with (both
/// with CollisionSettings::with_bodies, filters passing): inside by the generalized winding number
/// of b's triangles (|w| > ½) and farther in than 1e-9 m. The collisions keep a start free of
/// crossings free of them, and a start with crossings keeps them: such a body would stay
/// caught inside the other. Bodies without a closed surface (a cloth) have no inside and are
/// not checked as b.
void check_bodies_apart(std::string_view file, const JsonNode& bodies, const Scene& scene);

}  // namespace ressort::scene::detail
