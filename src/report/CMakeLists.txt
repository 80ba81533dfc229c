# report: aggregate finished (or running) trials into the thesis' Table 2.1 (Markdown) and
# Figure 2.3, the population figures and the best agents' gait, as drawing code on draw::Canvas (SVG here; PNG and PDF
# through raster, in the cli). Reads only the files a run writes (manifest.json, generations.csv, through
# runfolder); knows nothing of how they were made. Drawing and statistics only: not on a simulated path, so the
# statistical distributions may come from Boost.Math (which calls libm).
add_library(erl2d_report STATIC trial_table.cpp trial_folders.cpp sample_stats.cpp two_sample_test.cpp paired_test.cpp ranks.cpp
            aggregate.cpp method_order.cpp markdown_table.cpp report_markdown.cpp nice_ticks.cpp figure.cpp curve_svg.cpp population.cpp report_csv.cpp
            gait_summary.cpp gait_table.cpp gait_figure.cpp)
target_link_libraries(erl2d_report PUBLIC erl2d_draw erl2d_runfolder erl2d_core fmt::fmt PRIVATE Boost::headers)
erl2d_deterministic(erl2d_report)
