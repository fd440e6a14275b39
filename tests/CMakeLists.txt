find_package(GTest REQUIRED)
include(GoogleTest)

# Shared scenes and meshes for tests: the scene suite of the repo, and the reference meshes of
# ../shared when present (tests skip with a message when they are absent).
set(RESSORT_SCENES_DIR ${PROJECT_SOURCE_DIR}/compare/scenes)

add_subdirectory(engine)
if(RESSORT_BUILD_TOOLS)
  add_subdirectory(meshes)
  add_subdirectory(tools)
  add_subdirectory(compare)
endif()
add_subdirectory(benchmarks)
