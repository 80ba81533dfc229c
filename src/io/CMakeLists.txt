# io: trial snapshots (cereal portable binary with a checked header), their crash-safe files and
# a JSON dump for humans. The only user of cereal. Depends on evo, rl, morph and core.
find_package(cereal REQUIRED)
add_library(erl2d_io STATIC
  trial_snapshot.cpp
  archive.cpp
  learner_shape.cpp
  type_formats.cpp
  snapshot_payload.cpp
  value_codec.cpp
  policy_file.cpp
  snapshot_format.cpp
  snapshot_file.cpp
  snapshot_json.cpp)
target_link_libraries(erl2d_io PUBLIC erl2d_runfolder erl2d_evo erl2d_rl erl2d_morph erl2d_core PRIVATE cereal::cereal)
# cereal's class-version registry is a process-wide map: lock it, snapshots may be written from
# several threads (one per trial).
target_compile_definitions(erl2d_io PRIVATE CEREAL_THREAD_SAFE=1)
erl2d_deterministic(erl2d_io)
