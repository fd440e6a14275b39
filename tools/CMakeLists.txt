# The `ressort` command. CLI11 and fmt enter the build here only.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)

add_executable(ressort
  ressort/main.cpp
  ressort/run_command.cpp
  ressort/partial_file.cpp
  ressort/frame_writer.cpp
  ressort/integrator_list.cpp
  ressort/stability_command.cpp
)
target_link_libraries(ressort PRIVATE ressort::scene ressort::engine CLI11::CLI11 fmt::fmt
                      ressort_warnings)
