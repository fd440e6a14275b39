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
