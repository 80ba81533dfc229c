# viz: pictures (SVG) of bodies and runs, and the frames of an episode's video as drawing code on
# draw::Canvas (rendered by raster, in the cli). Depends on sim and draw. Drawing only: nothing here is on a
# simulated or trained path, so it may use <cmath>.
add_library(erl2d_viz STATIC body_svg.cpp link_shapes.cpp contact_sheet.cpp episode_svg.cpp episode_frame.cpp episode_strip.cpp ground.cpp)
target_link_libraries(erl2d_viz PUBLIC erl2d_sim erl2d_draw fmt::fmt)
erl2d_deterministic(erl2d_viz)
