# golden: the goldens of every layer (det math, RNG, physics, PPO, training, trials) as exact text
# files, and their exact comparison with a first-divergence report. Depends on exp, io, report
# and what they use; only cli uses it.
add_library(erl2d_golden STATIC
  exact_text.cpp
  table.cpp
  golden_text.cpp
  divergence.cpp
  build_stamp.cpp
  body_file.cpp
  det_math_golden.cpp
  rng_golden.cpp
  physics_golden.cpp
  ppo_update_golden.cpp
  es_update_golden.cpp
  train_golden.cpp
  layers.cpp
  trial_golden.cpp
  verify_run.cpp
  golden_set.cpp)
target_link_libraries(erl2d_golden PUBLIC erl2d_exp erl2d_io erl2d_report erl2d_rl erl2d_env erl2d_sim erl2d_morph erl2d_core)
erl2d_deterministic(erl2d_golden)
