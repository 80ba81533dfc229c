# exp: configuration and (later) seeding, parallel evaluation and the generation loop.
# Depends on env, sim, morph, core.
add_library(erl2d_exp STATIC config.cpp scripted_run.cpp env_benchmark.cpp train_episode.cpp ppo_benchmark.cpp)
target_link_libraries(erl2d_exp PUBLIC erl2d_rl erl2d_env erl2d_sim erl2d_morph erl2d_core PRIVATE tomlplusplus::tomlplusplus)
erl2d_deterministic(erl2d_exp)
