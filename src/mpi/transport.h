#pragma once
// Sending and receiving messages between ranks (private to the mpi module). Every send is
// nonblocking and its bytes are kept until MPI is done with them: two ranks that send each
// other a large message at the same moment (a task one way, a result the other) would deadlock
// with blocking sends. Only one thread of a process calls these (MPI_THREAD_SERIALIZED).
#include <memory>
#include <string>
#include <vector>

#include "mpi/message.h"

namespace erl2d::mpi {

class Transport {
 public:
  Transport();
  ~Transport();  // cancels nothing: call flush() first where sends must arrive
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  void send(int rank, const Message& m);
  // One waiting message, if any: true with `from` and `m` set. A message that does not decode
  // is an InputError naming its rank.
  bool receive(int& from, Message& m);
  // Completes the sends that MPI has finished with (call it in every loop turn).
  void progress();
  // Waits until every send has completed (before MPI_Finalize). false: `seconds` passed first.
  bool flush(double seconds);

 private:
  struct Pending;
  std::vector<std::unique_ptr<Pending>> pending_;
};

}  // namespace erl2d::mpi
