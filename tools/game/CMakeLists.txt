# ressort-jelly-game: fling a jelly across a course (README.md, "Jelly game"). Built with the
# playground (RESSORT_BUILD_PLAYGROUND), whose renderer, camera, headless EGL context, PNG writer,
# frame stats and recording format it reuses.

# The game's logic: the engine's public API and the recording format only, no GL, so the replay
# test (tests/game/) links it alone.
add_library(ressort_jelly_game_logic STATIC
  bodies.cpp
  course.cpp
  game.cpp
  game_log.cpp
)
target_include_directories(ressort_jelly_game_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ressort_jelly_game_logic PUBLIC ressort_recording ressort::engine
                      PRIVATE ressort_warnings)

add_executable(ressort-jelly-game
  main.cpp
  game_options.cpp
  game_view.cpp
  game_hud.cpp
  game_headless.cpp
  game_window.cpp
)
target_link_libraries(ressort-jelly-game PRIVATE ressort_jelly_game_logic ressort_playground
                      ressort_warnings)
