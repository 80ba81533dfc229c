#pragma once
// Single values in the snapshot payload's encoding (cereal's portable binary archive,
// little-endian on every host, every class versioned, every length checked before anything is
// allocated): what a dispatcher needs to send evaluation tasks and their results to another
// process (an MPI rank) and read them back bit for bit. The encoding of a type is exactly the
// one snapshot files use for it (docs/snapshots.md).
//
//   io::ValueWriter w;  w.u64(seed);  w.morphology(body);  std::string bytes = w.bytes();
//   io::ValueReader r(bytes, "rank 3");  seed = r.u64();  body = r.morphology();  r.finish();
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "evo/individual.h"
#include "io/trial_snapshot.h"
#include "morph/morphology.h"
#include "rl/learner_state.h"

namespace erl2d::io {

class ValueWriter {
 public:
  ValueWriter();
  ~ValueWriter();
  ValueWriter(const ValueWriter&) = delete;
  ValueWriter& operator=(const ValueWriter&) = delete;

  void u64(std::uint64_t v);
  void i64(std::int64_t v);
  void i32(int v);
  void boolean(bool v);
  void f32(float v);                    // raw bits: NaN payloads and -0 survive
  void f64(double v);                   // raw bits
  void text(const std::string& v);      // u64 length + bytes
  void morphology(const morph::Morphology& v);
  void learner(const rl::LearnerState& v);        // without its parts (the cereal layout)
  void learner_parts(const rl::LearnerState& v);  // its parts (io/type_formats.h), after learner()
  void individual(const evo::Individual& v);
  void episode(const EpisodeDone& v);

  // The bytes so far (the endianness flag first); the writer is finished after this (any
  // further call is a std::logic_error).
  std::string bytes();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads what a ValueWriter wrote, in the same order. Every problem (too few bytes, a length over
// io/snapshot_limits.h, a class version newer than this build, a learner whose parts disagree
// in shape) is an InputError "SOURCE: corrupt ...".
class ValueReader {
 public:
  ValueReader(std::string_view bytes, std::string source);  // the bytes must outlive the reader
  ~ValueReader();
  ValueReader(const ValueReader&) = delete;
  ValueReader& operator=(const ValueReader&) = delete;

  std::uint64_t u64();
  std::int64_t i64();
  int i32();
  bool boolean(const char* what);
  float f32();
  double f64();
  std::string text(const char* what);
  morph::Morphology morphology();
  rl::LearnerState learner();
  void learner_parts(rl::LearnerState& v);        // reads what learner_parts(v) wrote into v
  evo::Individual individual();
  EpisodeDone episode();
  // A count of elements that each take at least min_bytes: checked against the vector cap and
  // the bytes that remain, so the caller may allocate it.
  std::uint64_t count(const char* what, std::uint64_t min_bytes);

  // InputError when bytes remain after the last value read.
  void finish();
  // Whether a class was read at a version this build no longer writes (io/archive.h's migration):
  // then the values encode to today's bytes, not to the ones read.
  bool migrated() const;

  struct Impl;  // opaque: the archive over the bytes

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace erl2d::io
