# rl: rollout buffer, GAE, normalisers, the PPO update and the learner state. Depends on nn, core.
add_library(erl2d_rl STATIC ppo_params.cpp running_stats.cpp gae.cpp learner_state.cpp learner_inheritance.cpp es_params.cpp es_learner.cpp ppo_loss.cpp ppo_learner.cpp)
target_link_libraries(erl2d_rl PUBLIC erl2d_nn erl2d_core)
erl2d_deterministic(erl2d_rl)
