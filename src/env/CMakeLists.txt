# env: the locomotion task (observation, action, reward) over a sim World. Depends on sim, core.
# Reward plug-ins are the .cpp files of plugins/, registered in plugins/plugins.def.
file(GLOB ERL2D_ENV_PLUGINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.cpp)
add_library(erl2d_env STATIC env_params.cpp forward_velocity_reward.cpp standing_height_reward.cpp reward_registry.cpp
            walker_env.cpp gait_meter.cpp ${ERL2D_ENV_PLUGINS})
target_link_libraries(erl2d_env PUBLIC erl2d_sim erl2d_core PRIVATE fmt::fmt)
erl2d_deterministic(erl2d_env)
