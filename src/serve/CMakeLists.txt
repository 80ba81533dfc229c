# serve: erl2d serve, a read-only web page over run folders (docs/serve.md): the catalogue of
# runs and trials read from their files, the pages (built in), the replays a page asks for, and
# the HTTP server (cpp-httplib, Debian's libcpp-httplib-dev). On picture, report, exp and what
# they use. Nothing here is on a simulated or trained path.
add_library(erl2d_serve STATIC request_path.cpp catalog.cpp comparison.cpp pages.cpp replay_queue.cpp server.cpp)
target_link_libraries(erl2d_serve PUBLIC erl2d_picture erl2d_report erl2d_exp erl2d_io erl2d_runfolder erl2d_core
                      fmt::fmt PRIVATE PkgConfig::HTTPLIB)
erl2d_deterministic(erl2d_serve)
