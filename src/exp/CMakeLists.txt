# exp: configuration, seeds, episodes, parallel evaluation, the trial loop (ERL and RL-only),
# benchmarks. Depends on evo, rl, env, sim, morph, core.
# Learner plug-ins are the .cpp files of learners/, registered in learners/plugins.def.
file(GLOB ERL2D_EXP_LEARNERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learners/*.cpp)
add_library(erl2d_exp STATIC ${ERL2D_EXP_LEARNERS} config.cpp experiment_params.cpp snapshot_params.cpp seed_list.cpp scripted_run.cpp env_benchmark.cpp train_episode.cpp episode_runner.cpp ppo_benchmark.cpp evaluation.cpp trial.cpp
            replay.cpp run.cpp liveness_beat.cpp stop_signal.cpp task_codec.cpp learner_registry.cpp controller_streams.cpp controller_choice.cpp inheritance.cpp design_learning.cpp es_benchmark.cpp)
target_link_libraries(erl2d_exp PUBLIC erl2d_io erl2d_evo erl2d_rl erl2d_env erl2d_sim erl2d_morph erl2d_core PRIVATE tomlplusplus::tomlplusplus)
erl2d_deterministic(erl2d_exp)
