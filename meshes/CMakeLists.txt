# ressort::meshes — mesh files -> particle/spring networks (assimp import, welding, cloth and
# jelly builders, tet-mesh readers) and frames back to files. assimp enters the build here and
# only here, PRIVATE: no assimp type is in a public header.
find_package(assimp 5.2 REQUIRED)

add_library(ressort_meshes
  src/meshes/body_def.cpp
  src/meshes/cloth.cpp
  src/meshes/frame_export.cpp
  src/meshes/gmsh_reader.cpp
  src/meshes/import.cpp
  src/meshes/input_limits.cpp
  src/meshes/jelly.cpp
  src/meshes/load_network.cpp
  src/meshes/medit_reader.cpp
  src/meshes/memory_limit.cpp
  src/meshes/mesh_file.cpp
  src/meshes/network.cpp
  src/meshes/network_builder.cpp
  src/meshes/obj_text.cpp
  src/meshes/off_reader.cpp
  src/meshes/placement.cpp
  src/meshes/ply_reader.cpp
  src/meshes/polygon_file.cpp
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
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# assimp is PRIVATE, but a static ressort_meshes still needs it at link time: the installed
# package finds it for its users (engine/cmake/ressortConfig.cmake.in).
target_link_libraries(ressort_meshes
  PUBLIC ressort::engine
  PRIVATE assimp::assimp $<BUILD_INTERFACE:ressort_warnings>)

install(TARGETS ressort_meshes EXPORT ressortTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# ressort::scene — scene files (JSON), in a room of its own (scene/README.md); it needs meshes.
if(RESSORT_BUILD_SCENE)
  add_subdirectory(scene)
endif()

