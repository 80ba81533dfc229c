#pragma once
// Where the evaluations of `run` and `resume` go: worker threads here, or with --mpi the worker
// ranks of the MPI job this process belongs to (mpi/dispatcher.h). Results are the same bits
// either way.
//
//   EvaluationBackend backend(a.mpi, a.threads);
//   if (backend.worker()) return backend.serve();   // ranks 1..N-1
//   ... exp::run_trial(..., backend.dispatcher(), ...) // this machine, or rank 0
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "exp/evaluation.h"

namespace erl2d::cli {

struct MpiOptions {
  bool enabled = false;  // --mpi: rank 0 runs the trials, ranks 1..N-1 evaluate
  int timeout_s = 60;    // --mpi-timeout: a rank silent this long (s) is lost; typical 60
};
void add_mpi_options(CLI::App& sub, MpiOptions& mpi);

class EvaluationBackend {
 public:
  // Without --mpi: `threads` threads. With --mpi: joins the MPI job; on rank 0 waits for every
  // worker to report. InputError when this erl2d was built without MPI, or the process is not
  // one of at least 2 ranks.
  EvaluationBackend(const MpiOptions& mpi, int threads);
  // A lost rank (dispatcher's lost()): prints what was lost and the command that resumes, then
  // ends every rank with exit code 1 (MPI_Abort: MPI_Finalize would wait for the lost rank).
  ~EvaluationBackend();
  EvaluationBackend(const EvaluationBackend&) = delete;
  EvaluationBackend& operator=(const EvaluationBackend&) = delete;

  bool worker() const;  // an MPI rank other than 0
  int serve();          // a worker: evaluate what rank 0 sends until it is done; the exit code

  exp::EvaluationDispatcher& dispatcher();
  int threads() const;             // evaluations that run at once (every worker's threads with --mpi)
  int ranks() const;               // ranks of the MPI job, 0 without --mpi
  int workers() const;             // worker ranks (ranks() - 1), 0 without --mpi
  void use_workers(int k);         // with --mpi: tasks go to ranks 1..k only from now on (bench mpi)
  std::string describe() const;    // "2 thread(s)", "2 MPI worker rank(s) with 4 thread(s) in all"
  // What a lost rank's message tells the user to run (the command that resumes the whole run).
  void set_resume_command(std::string command) { resume_command_ = std::move(command); }

 private:
  struct Mpi;
  int threads_;
  double timeout_s_;
  std::unique_ptr<exp::ThreadDispatcher> local_;
  std::unique_ptr<Mpi> mpi_;
  std::string resume_command_;
};

}  // namespace erl2d::cli
