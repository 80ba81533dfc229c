#pragma once
// What the ranks of an MPI job say to each other, as bytes in io's value encoding (little-endian
// everywhere, every length checked). Rank 0 -> worker: hello (reply wanted), config, task, pause,
// heartbeat, stop. Worker -> rank 0: hello (its threads), episode, result, error, heartbeat.
#include <cstdint>
#include <string>
#include <string_view>

namespace erl2d::mpi {

enum class Kind : std::uint64_t {
  hello = 1,  // worker -> 0: value = its evaluation threads
  config,     // 0 -> worker: index = config id, value = config hash, payload = the config as TOML
  task,       // 0 -> worker: call, index = task index, value = config id, payload = exp::encode_task
  pause,      // 0 -> worker: call: its tasks stop at their next episode boundary (exp::PauseFlag)
  episode,    // worker -> 0: call, index = task, value = episode within the task, flag = it failed
  result,     // worker -> 0: call, index = task, payload = exp::encode_result
  error,      // worker -> 0: call, index = task, payload = what went wrong evaluating it
  heartbeat,  // either way, once a second when nothing else was sent: "still here"
  stop,       // 0 -> worker: no more tasks; finish and leave the job
};

struct Message {
  Kind kind = Kind::heartbeat;  // what this is
  std::uint64_t call = 0;       // the evaluate_all call a task belongs to (rank 0 numbers them)
  std::uint64_t index = 0;      // task index within the call, or config id
  std::int64_t value = 0;       // see Kind
  bool flag = false;            // see Kind
  std::string payload;          // see Kind
};

std::string encode_message(const Message& m);
// InputError "SOURCE: corrupt ..." when the bytes are not a message of this build.
Message decode_message(std::string_view bytes, const std::string& source);

}  // namespace erl2d::mpi
