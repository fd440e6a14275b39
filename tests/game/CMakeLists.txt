# The jelly game (tools/game/): its logic alone, without GL — the committed replay ends in its
# recorded state bit for bit, the fling's impulse, reset and respawn — and the executable replaying
# the same recording with and without rendering. About 7 s in release and 55 s under the asan
# preset, without the full run (6 s and 41 s), which is labelled heavy.
add_executable(game_tests game_test.cpp)
target_link_libraries(game_tests PRIVATE ressort_jelly_game_logic GTest::gtest_main
                      ressort_warnings)
target_compile_definitions(game_tests PRIVATE
  RESSORT_GAME_REPLAY="${CMAKE_CURRENT_SOURCE_DIR}/fling_landing.rec"
  RESSORT_GAME_FULL_RUN="${CMAKE_CURRENT_SOURCE_DIR}/full_run.rec")
ressort_discover_tests(game_tests HEAVY JellyGame.FullRunReachesTheTargetInFourFlings
                       PROPERTIES LABELS game TIMEOUT 120)

# The executable, as a user runs it: logic only, then rendered headless through EGL (skipped,
# exit 77, where no context can be made). lsan.supp: Mesa's libraries only, as the playground's.
add_test(NAME game.replay_no_render
         COMMAND ressort-jelly-game --no-render
                 --replay ${CMAKE_CURRENT_SOURCE_DIR}/fling_landing.rec)
add_test(NAME game.replay_headless
         COMMAND ressort-jelly-game --headless --size 320x180
                 --replay ${CMAKE_CURRENT_SOURCE_DIR}/fling_landing.rec
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/replay.png)
set_tests_properties(game.replay_no_render game.replay_headless PROPERTIES
  LABELS game TIMEOUT 120 SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "ends in the recorded state"
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/playground/lsan.supp")
