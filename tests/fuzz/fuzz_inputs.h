#pragma once
// What each fuzz target does with one input, shared with the regression test that replays the
// inputs the fuzzers found (tests/fuzz/test_fuzz_regressions.cpp), so both run the same code.
//
// A reader may refuse an input only with erl2d::InputError or erl2d::RuntimeError (the errors
// the CLI maps to exit codes 2 and 1). These functions let every other exception escape, and
// check round trips with check(), so that libFuzzer and the regression test report them.
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

namespace erl2d::fuzz {

// Each returns true when the reader accepted the input, false when it refused it with an
// InputError or RuntimeError.

// The morphology reader: parse_morphology; a good tree must write and read back to itself.
bool morphology(std::string_view bytes);
// The config reader: parse_config; to_toml of a good config must read back to the same config.
bool config(std::string_view bytes);
// The seed-list reader: parse_seed_list.
bool seed_list(std::string_view bytes);
// The snapshot decoder. Input that starts with the magic is decoded as a whole file
// (decode_snapshot); anything else as a payload (decode_payload), so that mutations reach the
// payload reader instead of stopping at a checksum. A good snapshot is also dumped as JSON (what
// `erl2d inspect` prints) and must encode back to the same payload.
bool snapshot(std::string_view bytes);

// Trial golden files (erl2d verify --golden reads any file a user names): parse_golden with the
// trial shape; an accepted golden's text reads back to itself.
bool trial_golden(std::string_view bytes);
// The run folder's results tables (generations, episodes, failures, controllers, timing.csv)
// through runfolder's reader, each table type on the same bytes; an accepted table's text reads
// back to itself.
bool run_tables(std::string_view bytes);
// manifest.json, run.json and liveness.json (report, resume, replay and serve read folders a
// user names); each accepted document's text reads back to itself.
bool run_json(std::string_view bytes);
// The course's rules file and its handout (tools/grade reads them from a kit).
bool course_rules(std::string_view bytes);
// What crosses between MPI ranks: evaluation tasks and results (exp/task_codec.h) and, in a build
// with MPI, the messages around them; each decodes and encodes back to the same bytes.
bool evaluation(std::string_view bytes);

// erl2d serve's request paths (serve/request_path.h): any path a client sends; a routed one
// names no file path (no segment "." or "..", nothing but [A-Za-z0-9._-] between the slashes).
bool request_path(std::string_view bytes);

// Policy files (erl2d.Policy.load_file, any file a user names): decode_policy; an accepted file
// encodes back to its own bytes.
bool policy_file(std::string_view bytes);

// Every target, by the name tests/fuzz/targets.txt gives it (the regression test checks that the
// two lists agree and that each target has a seed corpus).
struct Target {
  const char* name;
  bool (*run)(std::string_view bytes);
};
inline constexpr Target kTargets[] = {{"morphology", morphology},     {"config", config},
                                      {"seed_list", seed_list},       {"snapshot", snapshot},
                                      {"trial_golden", trial_golden}, {"run_tables", run_tables},
                                      {"run_json", run_json},         {"course_rules", course_rules},
                                      {"evaluation", evaluation},     {"request_path", request_path},
                                      {"policy_file", policy_file}};

// A broken invariant on input the reader accepted: print it and abort (a finding).
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "erl2d fuzz: invariant broken: %s\n", what);
  std::abort();
}
inline void check(bool ok, const char* what) {
  if (!ok) broken(what);
}

}  // namespace erl2d::fuzz
