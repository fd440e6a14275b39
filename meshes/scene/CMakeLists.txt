# ressort::scene — scene files (JSON) -> an engine Model, State and WorldSettings, and the mesh
# network of a scene's "mesh" section (format: README.md here; schema: scene.schema.json here).
# nlohmann_json enters the build here and only here (root README.md, "Conventions" 7: one target
# per outside dependency). It is header-only and PRIVATE, wrapped in BUILD_INTERFACE so the
# installed static library does not ask its users for it; no nlohmann type is in a public header.
find_package(nlohmann_json 3.11 REQUIRED)

add_library(ressort_scene
  src/scene_loader.cpp
  src/json_node.cpp
  src/overrides.cpp
  src/json_file.cpp
  src/mesh_section.cpp
  src/body_section.cpp
  src/finite_check.cpp
  src/scene_world.cpp
  src/bodies_apart.cpp
)
add_library(ressort::scene ALIAS ressort_scene)
# Parsing and checking a scene file is done once per run and is nlohmann_json's templates: -O1
# compiles it about a third faster than -O3 (tools/CMakeLists.txt), and no step runs here.
target_compile_options(ressort_scene PRIVATE $<$<CONFIG:Release>:-O1>
                                             $<$<CONFIG:Release>:-Wno-maybe-uninitialized>)
set_target_properties(ressort_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME ressort_scene)
target_include_directories(ressort_scene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Scenes may build their network from a mesh file (the "mesh" section); Scene carries the
# meshes::Network for export, hence ressort::meshes PUBLIC.
target_link_libraries(ressort_scene
  PUBLIC ressort::engine ressort::meshes
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:ressort_warnings>)

install(TARGETS ressort_scene EXPORT ressortTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES scene.schema.json README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/ressort/scene)
