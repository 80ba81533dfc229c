# picture: a trial folder's pictures as the command line and the served page both make them: one
# generation's contact sheet, an individual's episode replayed from the snapshot and checked
# against its record (the animated SVG; cli adds the strip and the video), the report's figures
# as SVG, PNG and PDF bytes. On exp, io, viz, report, raster and what they use. Drawing and
# checking only: the replay itself runs through exp, on the trial's own path.
add_library(erl2d_picture STATIC trial_folder.cpp figure_bytes.cpp generation_sheet.cpp checked_replay.cpp trained_controller.cpp)
target_link_libraries(erl2d_picture PUBLIC erl2d_exp erl2d_io erl2d_report erl2d_viz erl2d_raster erl2d_sim erl2d_morph
                      erl2d_runfolder erl2d_core fmt::fmt)
erl2d_deterministic(erl2d_picture)
