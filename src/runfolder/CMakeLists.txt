# runfolder: the one schema of what a run writes to its folder: file and folder names, the rows
# of generations.csv, episodes.csv and failures.csv (a struct each, one column list that drives
# writing, reading, snapshots and docs), the manifest, the run plan (run.json), and the
# best-of-generation rule. Every
# writer (exp) and reader (io, report, golden, cli) goes through it. On core only.
add_library(erl2d_runfolder STATIC csv_cell.cpp trial_files.cpp manifest.cpp best_of_generation.cpp run_plan.cpp liveness.cpp)
target_link_libraries(erl2d_runfolder PUBLIC erl2d_core fmt::fmt)
erl2d_deterministic(erl2d_runfolder)
