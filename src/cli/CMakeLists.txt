# cli: the `erl2d` executable; one subcommand table (commands.h). Depends on everything below.
# The sources are compiled once, as an object library, for erl2d, for the course's reference
# erl2d (tests/course/), which links the same objects with the reference tournament selection,
# and for the Python module (src/python), which runs the same command line (cli/entry.h) and
# prints a run's events as the command does (cli/run_display.h).
# main() alone is erl2d_cli_main's, which the two executables link.
add_library(erl2d_cli_objects OBJECT
  entry.cpp body_loading.cpp cmd_simulate.cpp cmd_render.cpp cmd_check.cpp cmd_bench.cpp cmd_train.cpp cmd_run.cpp
  cmd_resume.cpp train_output.cpp cmd_inspect.cpp run_display.cpp run_options.cpp cmd_report.cpp torch_anchor.cpp cmd_mutate.cpp
  cmd_grade.cpp cmd_replay.cpp cmd_export_policy.cpp cmd_serve.cpp cmd_verify.cpp cmd_golden.cpp evaluation_backend.cpp figure_files.cpp)
target_link_libraries(erl2d_cli_objects PUBLIC erl2d_course erl2d_picture erl2d_golden erl2d_report erl2d_exp erl2d_rl erl2d_viz erl2d_raster erl2d_env erl2d_sim
                      erl2d_morph erl2d_core CLI11::CLI11)
target_compile_definitions(erl2d_cli_objects PRIVATE ERL2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ERL2D_MPI)  # run/resume --mpi (cli/evaluation_backend.cpp)
  target_link_libraries(erl2d_cli_objects PUBLIC erl2d_mpi)
  target_compile_definitions(erl2d_cli_objects PRIVATE ERL2D_HAVE_MPI=1)
endif()
if(ERL2D_SERVE)  # erl2d serve (cli/cmd_serve.cpp)
  target_link_libraries(erl2d_cli_objects PUBLIC erl2d_serve)
  target_compile_definitions(erl2d_cli_objects PRIVATE ERL2D_HAVE_SERVE=1)
endif()
erl2d_deterministic(erl2d_cli_objects)
# CLI11 is header-only and large (each subcommand's file spent most of its 12-20 s of compile
# under the sanitizers parsing it): parse it once, with fmt and the standard headers the files
# share, in both of CI's builds. Outside headers only, so the module layering is unaffected.
target_precompile_headers(erl2d_cli_objects PRIVATE <CLI/CLI.hpp> <fmt/format.h> <algorithm> <filesystem> <string>
                          <vector>)
add_library(erl2d_cli_main OBJECT main.cpp)
target_link_libraries(erl2d_cli_main PUBLIC erl2d_cli_objects)
erl2d_deterministic(erl2d_cli_main)
add_executable(erl2d)
target_link_libraries(erl2d PRIVATE erl2d_cli_main erl2d_cli_objects)  # objects of both (not passed on)
erl2d_deterministic(erl2d)
