# cli: the `erl2d` executable; one subcommand table (commands.h). Depends on everything below.
set(ERL2D_CLI_SOURCES main.cpp body_loading.cpp cmd_simulate.cpp cmd_render.cpp cmd_check.cpp cmd_bench.cpp cmd_train.cpp cmd_run.cpp cmd_resume.cpp cmd_inspect.cpp stop_signal.cpp trial_runner.cpp cmd_report.cpp torch_anchor.cpp
    cmd_mutate.cpp cmd_grade.cpp cmd_replay.cpp trial_folder.cpp cmd_verify.cpp cmd_golden.cpp)
add_executable(erl2d ${ERL2D_CLI_SOURCES})
target_link_libraries(erl2d PRIVATE erl2d_golden erl2d_report erl2d_exp erl2d_rl erl2d_viz erl2d_env erl2d_sim erl2d_morph erl2d_core CLI11::CLI11)
erl2d_deterministic(erl2d)
target_compile_definitions(erl2d PRIVATE ERL2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The course's reference erl2d (tests/course/) is built from the same sources with the reference
# tournament selection linked in.
list(TRANSFORM ERL2D_CLI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(ERL2D_CLI_SOURCES ${ERL2D_CLI_SOURCES} PARENT_SCOPE)
