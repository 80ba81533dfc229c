# draw: the one drawing interface (draw::Canvas) that figures and frames are written against,
# and its SVG backend. On core only; the Cairo backend (PNG, PDF, video frames) is raster's.
add_library(erl2d_draw STATIC svg_canvas.cpp)
target_link_libraries(erl2d_draw PUBLIC erl2d_core fmt::fmt)
erl2d_deterministic(erl2d_draw)
