#pragma once
/// \file
/// One call from a mesh file to a network: reads the file (assimp for surfaces, the tet readers
/// for .node/.ele/.msh/.vtk) and builds a cloth or a jelly.

#include <filesystem>

#include "ressort/meshes/network.hpp"
#include "ressort/meshes/network_options.hpp"

namespace ressort::meshes {

/// The network of `file` built with `options`: a tet-mesh file becomes a tet jelly; a surface
/// becomes a cloth or a lattice jelly according to options.body. Throws MeshError (one line
/// naming the file) for anything it cannot use, including a tet mesh asked to be a cloth.
Network load_network(const std::filesystem::path& file, const NetworkOptions& options);

}  // namespace ressort::meshes
