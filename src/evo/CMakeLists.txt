# evo: population members, selection (AFPO) and mutation operators, the generation step.
# Depends on morph and core only: fitness arrives from outside (exp evaluates).
# Plug-in operators are the .cpp files of plugins/, registered in plugins/plugins.def.
file(GLOB ERL2D_EVO_PLUGINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.cpp)
add_library(erl2d_evo STATIC
  body_sites.cpp
  body_names.cpp
  weighted_pick.cpp
  finish_mutant.cpp
  design_scale.cpp
  geom_overlaps.cpp
  part_shapes.cpp
  mutation_params.cpp
  plugin_section.cpp
  segment_geometry.cpp
  add_segment.cpp
  remove_segment.cpp
  add_remove_segment.cpp
  reshape.cpp
  grow_limb.cpp
  body_edit.cpp
  afpo_selection.cpp
  keep_best_half_selection.cpp
  registry.cpp
  generation.cpp
  ${ERL2D_EVO_PLUGINS})
# Each plug-in stays an object of its own, out of the unity batches: the course's executables and
# the student kit link their own make_tournament_selection in place of plugins/tournament_selection.cpp,
# which works only while nothing else the linker needs shares that object.
set_source_files_properties(${ERL2D_EVO_PLUGINS} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(erl2d_evo PUBLIC erl2d_morph erl2d_core)
erl2d_deterministic(erl2d_evo)
