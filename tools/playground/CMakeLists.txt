# ressort-playground: opens a scene or mesh, draws it lit and lets the mouse drag it (GLFW window,
# Dear ImGui panel), or renders it headless through Mesa's surfaceless EGL into a PNG. Every GL
# dependency enters the build here only; the engine and the scene loader link none.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLAYGROUND_GL REQUIRED IMPORTED_TARGET glfw3 epoxy egl libpng)
# Debian's libimgui-dev is a static libimgui.a with its GLFW and OpenGL 3 backends compiled in.
pkg_check_modules(PLAYGROUND_IMGUI REQUIRED IMPORTED_TARGET imgui)

# The recording format and the state hash need only the engine: the jelly game's logic and its
# replay test (tests/game/) link them without any GL library.
add_library(ressort_recording STATIC recording.cpp)
target_include_directories(ressort_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ressort_recording PUBLIC ressort::engine PRIVATE ressort_warnings)

# Everything but main(): the test links nothing of it (it runs the executable), but keeping the
# pieces in a library lets the jelly game (tools/game/) reuse them.
add_library(ressort_playground STATIC
  camera.cpp
  view.cpp
  collider_mesh.cpp
  frame_stats.cpp
  headless_context.cpp
  input_log.cpp
  options.cpp
  panel.cpp
  png_file.cpp
  renderer.cpp
  sidecar.cpp
  simulation.cpp
  imgui_window.cpp
  window_app.cpp
  headless_app.cpp
)
target_include_directories(ressort_playground PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# SYSTEM: third-party headers are not held to our warning flags.
target_include_directories(ressort_playground SYSTEM PUBLIC ${PLAYGROUND_IMGUI_INCLUDE_DIRS}
                                                           ${PLAYGROUND_GL_INCLUDE_DIRS})
target_link_libraries(ressort_playground PUBLIC ressort_recording ressort::scene ressort::meshes
                      ressort::engine
                      PkgConfig::PLAYGROUND_IMGUI PkgConfig::PLAYGROUND_GL ${CMAKE_DL_LIBS}
                      PRIVATE ressort_warnings)

add_executable(ressort-playground main.cpp)
target_link_libraries(ressort-playground PRIVATE ressort_playground ressort_warnings)
target_compile_definitions(ressort-playground PRIVATE
  RESSORT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/compare/scenes/hanging_cloth.json")
