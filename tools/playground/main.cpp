// ressort-playground: opens a scene or mesh file and plays it (README.md, "Playground").
#include <exception>
#include <iostream>

#include "headless_app.hpp"
#include "input_log.hpp"
#include "options.hpp"
#include "ressort/scene/scene_error.hpp"
#include "simulation.hpp"
#include "window_app.hpp"

int main(int argc, char** argv) {
  using namespace ressort::playground;
  Options options;
  try {
    options = parse_options(argc, argv, RESSORT_DEFAULT_SCENE);
  } catch (const UsageError& e) {
    std::cerr << "ressort-playground: " << e.what() << '\n';
    return exit_bad_input;
  }
  if (options.help) {
    std::cout << usage();
    return exit_ok;
  }
  try {
    Simulation sim(options.file, options.sets);
    return options.headless ? run_headless(options, sim) : run_window(options, sim);
  } catch (const RecordingError& e) {
    std::cerr << "ressort-playground: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const ressort::scene::SceneError& e) {
    std::cerr << "ressort-playground: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "ressort-playground: " << e.what() << '\n';
    return exit_failure;
  }
}
