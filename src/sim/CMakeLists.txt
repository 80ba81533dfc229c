# sim: the only user of Box2D. Compiles a morphology into a Model, builds and steps a World.
# Depends on core and morph. Every executable linking it also gets the libm interposer.
add_library(erl2d_sim STATIC sim_params.cpp model.cpp terrain.cpp world.cpp)
target_link_libraries(erl2d_sim PUBLIC erl2d_core erl2d_morph box2d::box2d)
target_sources(erl2d_sim INTERFACE "$<BUILD_INTERFACE:$<TARGET_OBJECTS:erl2d_libm_interpose>>"
                                   "$<INSTALL_INTERFACE:$<TARGET_OBJECTS:erl2d::erl2d_libm_interpose>>")  # cmake/Install.cmake
erl2d_deterministic(erl2d_sim)
