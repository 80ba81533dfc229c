#include "fuzz/fuzz_inputs.h"

#include <vector>

#include "core/error.h"
#include "course/rules.h"
#include "exp/config.h"
#include "exp/seed_list.h"
#include "exp/task_codec.h"
#include "golden/golden_text.h"
#include "golden/trial_golden.h"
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
#include "runfolder/manifest.h"
#include "runfolder/run_plan.h"
#include "runfolder/timing_row.h"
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

}  // namespace

bool morphology(std::string_view bytes) {
  return accepted([&] {
    std::vector<std::string> warnings;
    const morph::Morphology m = morph::parse_morphology(bytes, "fuzz.xml", {}, &warnings);
    // The canonical text of an accepted tree must read back to the same tree (run folders and
    // snapshots rely on it).
    const std::string text = morph::write_morphology(m);
    morph::Morphology again;
    try {
      again = morph::parse_morphology(text, "fuzz.xml");
    } catch (const InputError&) {
      broken("an accepted morphology's canonical text is refused");
    }
    check(morph::without_locations(again) == morph::without_locations(m), "write then read changes a morphology");
    check(morph::write_morphology(again) == text, "the canonical text is not stable");
  });
}

bool config(std::string_view bytes) {
  return accepted([&] {
    const exp::Config c = exp::parse_config(bytes, "fuzz.toml");
    // resume parses the resolved text a snapshot holds and requires the same hash.
    const std::string text = exp::to_toml(c);
    exp::Config again;
    try {
      again = exp::parse_config(text, "fuzz.toml");
    } catch (const InputError&) {
      broken("an accepted config's resolved TOML is refused");
    }
    check(exp::to_toml(again) == text, "to_toml then parse_config changes a config");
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

// parse(text(parse(x))) gives text(parse(x)) again: what a reader accepts, its writer writes in
// a form the reader reads back to the same thing.
template <class Row>
void table_round_trip(std::string_view bytes) {
  std::vector<Row> rows;
  try {
    rows = runfolder::parse_table<Row>(bytes, "fuzz.csv").rows;
  } catch (const InputError&) {
    return;  // refused: fine (the other tables may accept it)
  }
  const std::string text = runfolder::table_text(rows);
  std::vector<Row> again;
  try {
    again = runfolder::parse_table<Row>(text, "fuzz.csv").rows;
  } catch (const InputError&) {
    broken("an accepted results table's text is refused");
  }
  check(runfolder::table_text(again) == text, "a results table's text is not stable");
}

}  // namespace

bool trial_golden(std::string_view bytes) {
  return accepted([&] {
    const golden::GoldenFile g = golden::parse_golden(bytes, "fuzz.csv", golden::trial_golden_shape());
    const std::string text = golden::to_text(g);
    golden::GoldenFile again;
    try {
      again = golden::parse_golden(text, "fuzz.csv", golden::trial_golden_shape());
    } catch (const InputError&) {
      broken("an accepted golden's text is refused");
    }
    check(golden::to_text(again) == text, "a golden's text is not stable");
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
    const runfolder::Manifest m = runfolder::parse_manifest(bytes, "manifest.json");
    const std::string text = runfolder::manifest_json(m);
    runfolder::Manifest again;
    try {
      again = runfolder::parse_manifest(text, "manifest.json");
    } catch (const InputError&) {
      broken("an accepted manifest's text is refused");
    }
    check(runfolder::manifest_json(again) == text, "a manifest's text is not stable");
  });
  const bool plan = accepted([&] {
    const runfolder::RunPlan p = runfolder::parse_run_plan(std::string(bytes), "run.json");
    const std::string text = runfolder::run_plan_text(p);
    runfolder::RunPlan again;
    try {
      again = runfolder::parse_run_plan(text, "run.json");
    } catch (const InputError&) {
      broken("an accepted run plan's text is refused");
    }
    check(runfolder::run_plan_text(again) == text, "a run plan's text is not stable");
  });
  return manifest || plan;
}

bool course_rules(std::string_view bytes) {
  const bool rules = accepted([&] { course::parse_course_rules(bytes, "tournament.csv"); });
  const bool handout = accepted([&] { course::parse_handout(bytes, "handout.csv"); });
  return rules || handout;
}

bool evaluation(std::string_view bytes) {
  const bool task = accepted([&] {
    const exp::EvaluationTask t = exp::decode_task(bytes, "fuzz.bin");
    check(exp::encode_task(t) == bytes, "decode then encode changes an evaluation task");
  });
  const bool result = accepted([&] {
    const exp::EvaluationResult r = exp::decode_result(bytes, "fuzz.bin");
    check(exp::encode_result(r) == bytes, "decode then encode changes an evaluation result");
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
