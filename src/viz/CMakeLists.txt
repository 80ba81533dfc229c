# viz: pictures (SVG) of bodies and runs. Depends on sim. Drawing only: nothing here is on a
# simulated or trained path, so it may use <cmath>.
add_library(erl2d_viz STATIC body_svg.cpp link_shapes.cpp contact_sheet.cpp episode_svg.cpp)
target_link_libraries(erl2d_viz PUBLIC erl2d_sim fmt::fmt)
erl2d_deterministic(erl2d_viz)
