# cli: the `erl2d` executable; one subcommand table (commands.h). Depends on everything below.
add_executable(erl2d main.cpp body_loading.cpp cmd_simulate.cpp cmd_render.cpp cmd_check.cpp cmd_bench.cpp cmd_train.cpp cmd_run.cpp cmd_resume.cpp cmd_inspect.cpp stop_signal.cpp trial_runner.cpp cmd_report.cpp cmd_verify.cpp cmd_golden.cpp torch_anchor.cpp)
target_link_libraries(erl2d PRIVATE erl2d_golden erl2d_report erl2d_exp erl2d_rl erl2d_viz erl2d_env erl2d_sim erl2d_morph erl2d_core CLI11::CLI11)
erl2d_deterministic(erl2d)
target_compile_definitions(erl2d PRIVATE ERL2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
