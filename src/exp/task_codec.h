#pragma once
// Evaluation tasks and results as bytes (io/value_codec.h: the snapshot payload's checked
// encoding), so a dispatcher can run them in another process (an MPI rank) and get the same
// bits back: decode(encode(x)) equals x in every bit, and evaluating a decoded task gives the
// result the original would.
#include <string>
#include <string_view>

#include "exp/evaluation.h"

namespace erl2d::exp {

std::string encode_task(const EvaluationTask& task);
// InputError "SOURCE: corrupt ..." when the bytes are not a task this build can read. `migrated`
// (when given): whether something was in a layout this build no longer writes, so that encoding
// the value gives today's bytes rather than `bytes` (a result from before the gait measures).
EvaluationTask decode_task(std::string_view bytes, const std::string& source, bool* migrated = nullptr);

std::string encode_result(const EvaluationResult& result);
EvaluationResult decode_result(std::string_view bytes, const std::string& source, bool* migrated = nullptr);

}  // namespace erl2d::exp
