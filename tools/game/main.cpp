// ressort-jelly-game: fling a jelly across a course of platforms (README.md, "Jelly game").
#include <exception>
#include <iostream>

#include "game.hpp"
#include "game_headless.hpp"
#include "game_options.hpp"
#include "game_window.hpp"
#include "recording.hpp"

int main(int argc, char** argv) {
  using namespace ressort::game;
  using namespace ressort::playground;
  GameOptions options;
  try {
    options = parse_game_options(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "ressort-jelly-game: " << e.what() << '\n';
    return exit_bad_input;
  }
  if (options.help) {
    std::cout << game_usage();
    return exit_ok;
  }
  try {
    Game game;
    return options.headless || options.no_render ? run_headless(options, game)
                                                 : run_window(options, game);
  } catch (const RecordingError& e) {
    std::cerr << "ressort-jelly-game: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "ressort-jelly-game: " << e.what() << '\n';
    return exit_failure;
  }
}
