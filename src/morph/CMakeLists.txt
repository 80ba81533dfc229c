# morph: the morphology tree, planar-MJCF read/write, validation. Depends on core only.
add_library(erl2d_morph STATIC
  morphology.cpp
  line_index.cpp
  number_list.cpp
  planar_rotation.cpp
  mjcf_schema.cpp
  mjcf_reader.cpp
  mjcf_writer.cpp
  validate.cpp
  without_locations.cpp
  solid_mass.cpp
  standing_height.cpp)
target_link_libraries(erl2d_morph PUBLIC erl2d_core PRIVATE pugixml::pugixml)
erl2d_deterministic(erl2d_morph)
