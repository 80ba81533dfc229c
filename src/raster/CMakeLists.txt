# raster: the Cairo backend of draw::Canvas (PNG, PDF, raw video frames) and videos through
# Debian's ffmpeg (a child process, frames on its stdin). The only user of Cairo. Drawing only:
# nothing here is on a simulated or trained path (Cairo and pixman may call libm freely).
add_library(erl2d_raster STATIC cairo_canvas.cpp video.cpp)
target_link_libraries(erl2d_raster PUBLIC erl2d_draw erl2d_core PRIVATE PkgConfig::CAIRO)
erl2d_deterministic(erl2d_raster)
