# ressort::scene — scene files (JSON) -> an engine Model, State and WorldSettings. nlohmann_json
# enters the build here and only here (ARCHITECTURE.md: one target per outside dependency); it is
# PRIVATE, so nothing that links ressort::scene sees it.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(ressort_scene
  src/scene/scene_loader.cpp
  src/scene/json_node.cpp
  src/scene/overrides.cpp
  src/scene/json_file.cpp
)
add_library(ressort::scene ALIAS ressort_scene)
set_target_properties(ressort_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME ressort_scene)
target_include_directories(ressort_scene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ressort_scene
  PUBLIC ressort::engine
  PRIVATE nlohmann_json::nlohmann_json ressort_warnings)

# ressort::meshes — mesh files -> particle/spring networks (assimp import, welding, cloth and
# jelly builders, tet-mesh readers) and frames back to files. assimp enters the build here and
# only here, PRIVATE: no assimp type is in a public header.
find_package(assimp 5.2 REQUIRED)

add_library(ressort_meshes
  src/meshes/cloth.cpp
  src/meshes/frame_export.cpp
  src/meshes/gmsh_reader.cpp
  src/meshes/import.cpp
  src/meshes/jelly.cpp
  src/meshes/load_network.cpp
  src/meshes/mesh_file.cpp
  src/meshes/network.cpp
  src/meshes/network_builder.cpp
  src/meshes/obj_text.cpp
  src/meshes/placement.cpp
  src/meshes/surface.cpp
  src/meshes/tet_mesh.cpp
  src/meshes/tetgen_reader.cpp
  src/meshes/token_reader.cpp
  src/meshes/topology.cpp
  src/meshes/vtk_reader.cpp
  src/meshes/weld.cpp
)
add_library(ressort::meshes ALIAS ressort_meshes)
set_target_properties(ressort_meshes PROPERTIES EXPORT_NAME meshes OUTPUT_NAME ressort_meshes)
target_include_directories(ressort_meshes
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ressort_meshes
  PUBLIC ressort::engine
  PRIVATE assimp::assimp ressort_warnings)

# Scenes may build their network from a mesh file (the "mesh" section); Scene carries the
# meshes::Network for export, hence PUBLIC.
target_sources(ressort_scene PRIVATE src/scene/mesh_section.cpp)
target_link_libraries(ressort_scene PUBLIC ressort::meshes)
