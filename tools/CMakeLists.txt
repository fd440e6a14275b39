# The `ressort` command. CLI11 and fmt enter the build here only.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)

add_executable(ressort
  ressort/main.cpp
  ressort/run_command.cpp
  ressort/checkpoint_file.cpp
  ressort/partial_file.cpp
  ressort/frame_writer.cpp
  ressort/integrator_list.cpp
  ressort/output_dir.cpp
  ressort/output_set.cpp
  ressort/interrupt.cpp
  ressort/stability_command.cpp
  ressort/threads_option.cpp
  ressort/plots_dir.cpp
)
target_link_libraries(ressort PRIVATE ressort::scene ressort::engine CLI11::CLI11 fmt::fmt
                      ressort_warnings)

# `ressort info`: mesh and scene files described as networks (ressort::meshes brings assimp).
target_sources(ressort PRIVATE ressort/info_command.cpp)
target_link_libraries(ressort PRIVATE ressort::meshes)

# `ressort compare`: the scene in Bullet and in ressort, compared (ressort::compare brings Bullet).
target_sources(ressort PRIVATE ressort/compare_command.cpp ressort/sweep_command.cpp
                               ressort/study_outputs.cpp)
target_link_libraries(ressort PRIVATE ressort::compare)
# `ressort sweep --submit slurm`: the sweep as a Slurm job array and a merge job (sbatch).
target_sources(ressort PRIVATE ressort/slurm_submit.cpp)
target_compile_definitions(ressort PRIVATE RESSORT_PLOTS_DIR="${PROJECT_SOURCE_DIR}/tools/plots")
# The command's own files are command-line and report glue (CLI11's and fmt's templates): the
# stepping runs in the engine, compiled at -O3. At -O1 they compile about a third faster, which
# is most of a fresh clone's `tools/run` (README.md, "Quick start"). GCC 12 at -O1 reports
# std::optional<double> as maybe uninitialized where it is not (as in the asan preset, also -O1).
target_compile_options(ressort PRIVATE $<$<CONFIG:Release>:-O1>
                                       $<$<CONFIG:Release>:-Wno-maybe-uninitialized>)
