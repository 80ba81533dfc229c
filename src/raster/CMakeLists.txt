# raster: the Cairo backend of draw::Canvas (PNG, PDF, raw video frames) and videos through
# Debian's ffmpeg (a child process, frames on its stdin). The only user of Cairo. Drawing only:
# nothing here is on a simulated or trained path (Cairo and pixman may call libm freely).
# -DERL2D_CAIRO=OFF (the aarch64 cross build) compiles no_cairo.cpp instead: PNG, PDF and video
# are then a RuntimeError that names the option.
if(ERL2D_CAIRO)
  add_library(erl2d_raster STATIC cairo_canvas.cpp png_size.cpp video.cpp)
  target_link_libraries(erl2d_raster PUBLIC erl2d_draw erl2d_core PRIVATE PkgConfig::CAIRO)
else()
  add_library(erl2d_raster STATIC no_cairo.cpp png_size.cpp video.cpp)
  target_link_libraries(erl2d_raster PUBLIC erl2d_draw erl2d_core)
endif()
erl2d_deterministic(erl2d_raster)
