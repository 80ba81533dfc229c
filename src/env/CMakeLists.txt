# env: the locomotion task (observation, action, reward) over a sim World. Depends on sim, core.
add_library(erl2d_env STATIC env_params.cpp walker_env.cpp)
target_link_libraries(erl2d_env PUBLIC erl2d_sim erl2d_core)
erl2d_deterministic(erl2d_env)
