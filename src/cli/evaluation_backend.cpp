#include "cli/evaluation_backend.h"

#include <fmt/format.h>

#include <cstdio>

#include "cli/decimal_option.h"
#include "exp/stop_signal.h"
#include "core/error.h"
#ifdef ERL2D_HAVE_MPI
#include "mpi/dispatcher.h"
#include "mpi/session.h"
#include "mpi/worker.h"
#endif

namespace erl2d::cli {

void add_mpi_options(CLI::App& sub, MpiOptions& mpi) {
  sub.add_flag("--mpi", mpi.enabled,
               "Evaluate on the ranks of an MPI job: `mpirun -n N erl2d ... --mpi` (N >= 2); rank 0 runs the trials, "
               "ranks 1..N-1 evaluate with --threads each; never changes results");
  add_decimal_option(sub, "--mpi-timeout", mpi.timeout_s,
                     "With --mpi: a rank that sends nothing for this many seconds is lost (died or hangs); the "
                     "snapshots are written and the job ends with exit code 1",
                     1, 86400);
}

#ifdef ERL2D_HAVE_MPI
struct EvaluationBackend::Mpi {
  mpi::Session session;
  std::unique_ptr<mpi::MpiDispatcher> dispatcher;  // rank 0 only
};
#else
struct EvaluationBackend::Mpi {};
#endif

EvaluationBackend::EvaluationBackend(const MpiOptions& mpi, int threads) : threads_(threads), timeout_s_(mpi.timeout_s) {
  if (!mpi.enabled) {
    local_ = std::make_unique<exp::ThreadDispatcher>(threads);
    return;
  }
#ifdef ERL2D_HAVE_MPI
  mpi_ = std::make_unique<Mpi>();
  if (mpi_->session.rank() == 0)
    mpi_->dispatcher = std::make_unique<mpi::MpiDispatcher>(mpi_->session, timeout_s_, [] { exp::request_stop(); });
#else
  throw InputError(
      "--mpi: this erl2d was built without MPI (CMake found no OpenMPI); install libopenmpi-dev and openmpi-bin "
      "(tools/install-deps does) and build again");
#endif
}

EvaluationBackend::~EvaluationBackend() {
#ifdef ERL2D_HAVE_MPI
  if (mpi_ && mpi_->dispatcher) {
    const std::string lost = mpi_->dispatcher->lost();
    if (!lost.empty()) {
      std::fflush(stdout);
      std::fprintf(stderr, "erl2d: error: the MPI job lost a rank: %s. The snapshots of the running trials are "
                           "written; continue the whole run with:\n  %s\n", lost.c_str(), resume_command_.c_str());
      std::fflush(stderr);
      mpi_->session.abort(1);
    }
    mpi_->dispatcher.reset();  // tells the workers to stop
  }
#endif
}

bool EvaluationBackend::worker() const {
#ifdef ERL2D_HAVE_MPI
  return mpi_ && mpi_->session.rank() != 0;
#else
  return false;
#endif
}

int EvaluationBackend::serve() {
#ifdef ERL2D_HAVE_MPI
  try {
    mpi::serve_evaluations(mpi_->session, threads_, timeout_s_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erl2d: error: %s\n", e.what());
    std::fflush(stderr);
    mpi_->session.abort(1);  // rank 0 is gone or talks nonsense: MPI_Finalize would wait for it
  }
#endif
  return 0;
}

exp::EvaluationDispatcher& EvaluationBackend::dispatcher() {
#ifdef ERL2D_HAVE_MPI
  if (mpi_) return *mpi_->dispatcher;
#endif
  return *local_;
}

int EvaluationBackend::threads() const {
#ifdef ERL2D_HAVE_MPI
  if (mpi_) return mpi_->dispatcher->threads();
#endif
  return threads_;
}

int EvaluationBackend::ranks() const {
#ifdef ERL2D_HAVE_MPI
  if (mpi_) return mpi_->session.size();
#endif
  return 0;
}

int EvaluationBackend::workers() const {
#ifdef ERL2D_HAVE_MPI
  if (mpi_) return mpi_->dispatcher->workers();
#endif
  return 0;
}

void EvaluationBackend::use_workers(int k) {
#ifdef ERL2D_HAVE_MPI
  if (mpi_) mpi_->dispatcher->use_workers(k);
#endif
  (void)k;
}

std::string EvaluationBackend::describe() const {
#ifdef ERL2D_HAVE_MPI
  if (mpi_)
    return fmt::format("{} MPI worker rank(s) with {} thread(s) in all ({})", mpi_->dispatcher->workers(),
                       mpi_->dispatcher->threads(), mpi_->session.library());
#endif
  return fmt::format("{} thread(s)", threads_);
}

}  // namespace erl2d::cli
