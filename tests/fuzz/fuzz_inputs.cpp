#include "fuzz/fuzz_inputs.h"

#include <cctype>
#include <optional>
#include <vector>

#include "core/error.h"
#include "course/rules.h"
#include "exp/config.h"
#include "exp/seed_list.h"
#include "exp/task_codec.h"
#include "golden/golden_text.h"
#include "golden/trial_golden.h"
#include "io/policy_file.h"
#include "io/snapshot_format.h"
#include "io/snapshot_json.h"
#include "io/snapshot_payload.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"
#include "runfolder/controller_row.h"
#include "runfolder/csv_table.h"
#include "runfolder/episode_row.h"
#include "runfolder/failure_row.h"
#include "runfolder/generation_row.h"
#include "runfolder/liveness.h"
#include "runfolder/manifest.h"
#include "runfolder/run_plan.h"
#include "runfolder/timing_row.h"
#if ERL2D_FUZZ_SERVE
#include "serve/request_path.h"
#endif
#if ERL2D_FUZZ_MPI
#include "mpi/message.h"
#endif

namespace erl2d::fuzz {
namespace {

// Runs f; true when it returns, false when it refuses with an erl2d error. Every other
// exception escapes to the caller (libFuzzer reports it as a crash).
template <class F>
bool accepted(F&& f) {
  try {
    f();
    return true;
  } catch (const InputError&) {
    return false;
  } catch (const RuntimeError&) {
    return false;
  }
}

// What a reader accepted, its writer writes as `text`; that text must read back (`parse`) to a
// value whose text is `text` again. `what` names the document in the finding.
template <class Parse, class Write>
auto reads_back(const std::string& text, Parse&& parse, Write&& write, const std::string& what) {
  decltype(parse(text)) again;
  try {
    again = parse(text);
  } catch (const InputError&) {
    broken(("an accepted " + what + "'s text is refused").c_str());
  }
  check(write(again) == text, (what + ": its text is not stable (written, read and written again, it changes)").c_str());
  return again;
}

}  // namespace

bool morphology(std::string_view bytes) {
  return accepted([&] {
    std::vector<std::string> warnings;
    const morph::Morphology m = morph::parse_morphology(bytes, "fuzz.xml", {}, &warnings);
    // The canonical text of an accepted tree must read back to the same tree (run folders and
    // snapshots rely on it).
    const morph::Morphology again = reads_back(
        morph::write_morphology(m), [](const std::string& t) { return morph::parse_morphology(t, "fuzz.xml"); },
        [](const morph::Morphology& x) { return morph::write_morphology(x); }, "morphology");
    check(morph::without_locations(again) == morph::without_locations(m), "write then read changes a morphology");
  });
}

bool config(std::string_view bytes) {
  return accepted([&] {
    const exp::Config c = exp::parse_config(bytes, "fuzz.toml");
    // resume parses the resolved text a snapshot holds and requires the same hash.
    reads_back(
        exp::to_toml(c), [](const std::string& t) { return exp::parse_config(t, "fuzz.toml"); },
        [](const exp::Config& x) { return exp::to_toml(x); }, "config (its resolved TOML)");
  });
}

bool seed_list(std::string_view bytes) {
  return accepted([&] { exp::parse_seed_list(bytes, "fuzz.txt"); });
}

bool snapshot(std::string_view bytes) {
  return accepted([&] {
    io::TrialSnapshot s;
    io::SnapshotInfo info;
    std::string_view payload = bytes;
    const bool whole_file = bytes.substr(0, io::kSnapshotMagic.size()) == io::kSnapshotMagic;
    if (whole_file) {
      s = io::decode_snapshot(bytes, "fuzz.bin", &info);
      payload = bytes.substr(info.header_bytes);
    }
    bool migrated = false;
    s = io::decode_payload(payload, "fuzz.bin", &migrated);
    io::snapshot_to_json(s, whole_file ? &info : nullptr);  // what `erl2d inspect` prints
    const std::string again = io::encode_payload(s);
    if (!migrated) {
      // One state, one file: a snapshot in the versions this build writes encodes back to its bytes.
      check(again == payload, "decode then encode changes a snapshot payload of a version this build writes");
      return;
    }
    // An older version migrates once, exactly: today's encoding decodes as today's version and
    // encodes to itself.
    bool still_old = true;
    const io::TrialSnapshot today = io::decode_payload(again, "fuzz.bin", &still_old);
    check(!still_old, "a migrated snapshot encodes in a version this build no longer writes");
    check(io::encode_payload(today) == again, "a migrated snapshot's encoding is not stable");
  });
}

namespace {

// Each results table type on the same bytes: refused, or read back from its own text.
template <class Row>
void table_round_trip(std::string_view bytes) {
  std::vector<Row> rows;
  try {
    rows = runfolder::parse_table<Row>(bytes, "fuzz.csv").rows;
  } catch (const InputError&) {
    return;  // refused: fine (the other tables may accept it)
  }
  reads_back(
      runfolder::table_text(rows), [](const std::string& t) { return runfolder::parse_table<Row>(t, "fuzz.csv").rows; },
      [](const std::vector<Row>& x) { return runfolder::table_text(x); }, "results table");
}

}  // namespace

bool trial_golden(std::string_view bytes) {
  return accepted([&] {
    const golden::GoldenFile g = golden::parse_golden(bytes, "fuzz.csv", golden::trial_golden_shape());
    reads_back(
        golden::to_text(g),
        [](const std::string& t) { return golden::parse_golden(t, "fuzz.csv", golden::trial_golden_shape()); },
        [](const golden::GoldenFile& x) { return golden::to_text(x); }, "trial golden");
  });
}

bool run_tables(std::string_view bytes) {
  return accepted([&] {
    table_round_trip<runfolder::GenerationRow>(bytes);
    table_round_trip<runfolder::EpisodeRow>(bytes);
    table_round_trip<runfolder::FailureRow>(bytes);
    table_round_trip<runfolder::ControllerRow>(bytes);
    table_round_trip<runfolder::TimingRow>(bytes);
  });
}

bool run_json(std::string_view bytes) {
  const bool manifest = accepted([&] {
    reads_back(
        runfolder::manifest_json(runfolder::parse_manifest(bytes, "manifest.json")),
        [](const std::string& t) { return runfolder::parse_manifest(t, "manifest.json"); },
        [](const runfolder::Manifest& x) { return runfolder::manifest_json(x); }, "manifest");
  });
  const bool plan = accepted([&] {
    reads_back(
        runfolder::run_plan_text(runfolder::parse_run_plan(std::string(bytes), "run.json")),
        [](const std::string& t) { return runfolder::parse_run_plan(t, "run.json"); },
        [](const runfolder::RunPlan& x) { return runfolder::run_plan_text(x); }, "run plan");
  });
  const bool liveness = accepted([&] {
    reads_back(
        runfolder::liveness_json(runfolder::parse_liveness(bytes, "liveness.json")),
        [](const std::string& t) { return runfolder::parse_liveness(t, "liveness.json"); },
        [](const runfolder::Liveness& x) { return runfolder::liveness_json(x); }, "liveness record");
  });
  return manifest || plan || liveness;
}

bool policy_file(std::string_view bytes) {
  return accepted([&] {
    check(io::encode_policy(io::decode_policy(bytes, "policy.bin")) == bytes, "a policy file encodes back to its bytes");
  });
}

bool request_path(std::string_view bytes) {
#if ERL2D_FUZZ_SERVE
  const std::optional<serve::Route> r = serve::route_of(bytes);
  if (!r) return false;
  std::string_view rest = bytes.substr(1);
  while (!rest.empty()) {
    const std::string_view seg = rest.substr(0, rest.find('/'));
    check(seg != "." && seg != ".." && !seg.empty(), "a routed path holds an empty, '.' or '..' segment");
    for (const char c : seg)
      check(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-',
            "a routed path holds a byte outside [A-Za-z0-9._-]");
    rest = seg.size() < rest.size() ? rest.substr(seg.size() + 1) : std::string_view();
  }
  return true;
#else
  (void)bytes;
  return false;
#endif
}

bool course_rules(std::string_view bytes) {
  const bool rules = accepted([&] { course::parse_course_rules(bytes, "tournament.csv"); });
  const bool handout = accepted([&] { course::parse_handout(bytes, "handout.csv"); });
  return rules || handout;
}

bool evaluation(std::string_view bytes) {
  // In today's layouts a value encodes back to its bytes; an older one migrates once, exactly.
  auto same_or_migrated = [&](auto decode, auto encode, const char* what) {
    bool migrated = false;
    const std::string again = encode(decode(bytes, &migrated));
    if (!migrated) return check(again == bytes, what);
    bool still_old = true;
    check(encode(decode(again, &still_old)) == again && !still_old, what);
  };
  const bool task = accepted([&] {
    same_or_migrated([](std::string_view b, bool* m) { return exp::decode_task(b, "fuzz.bin", m); },
                     [](const exp::EvaluationTask& t) { return exp::encode_task(t); },
                     "decode then encode changes an evaluation task");
  });
  const bool result = accepted([&] {
    same_or_migrated([](std::string_view b, bool* m) { return exp::decode_result(b, "fuzz.bin", m); },
                     [](const exp::EvaluationResult& r) { return exp::encode_result(r); },
                     "decode then encode changes an evaluation result (or its migration is not stable)");
  });
  bool message = false;
#if ERL2D_FUZZ_MPI
  message = accepted([&] {
    const mpi::Message m = mpi::decode_message(bytes, "fuzz.bin");
    check(mpi::encode_message(m) == bytes, "decode then encode changes an MPI message");
  });
#endif
  return task || result || message;
}

}  // namespace erl2d::fuzz
