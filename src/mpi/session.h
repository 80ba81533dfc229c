#pragma once
// One process's part in an MPI job (`mpirun -n N erl2d run ... --mpi`): MPI_Init_thread when
// constructed, MPI_Finalize when destroyed. Rank 0 runs the trials and hands evaluations to
// ranks 1..N-1 (mpi/dispatcher.h), which evaluate them (mpi/worker.h); results never depend on
// N or on the threads of each rank.
#include <string>

namespace erl2d::mpi {

class Session {
 public:
  // InputError when this process is not one of at least 2 ranks (started without mpirun, or
  // with -n 1) or the MPI library cannot serve a second thread (rank 0 talks to the workers from
  // a thread of its own: MPI_THREAD_SERIALIZED).
  Session();
  ~Session();  // MPI_Finalize, unless abort() ran
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }   // this process, 0 .. size-1
  int size() const { return size_; }   // ranks in the job, >= 2
  std::string library() const;          // e.g. "Open MPI v4.1.4"

  // Ends every rank of the job with `code` (MPI_Abort): the only way out when a rank is lost,
  // since MPI_Finalize would wait for it.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0;
  int size_ = 0;
};

}  // namespace erl2d::mpi
