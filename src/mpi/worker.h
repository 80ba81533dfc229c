#pragma once
// A worker rank (1..N-1) of an MPI job: evaluates the tasks rank 0 sends, `threads` at a time,
// and sends back each finished episode (for rank 0's progress and pause decisions) and each
// result, until rank 0 says stop. SIGINT, SIGTERM and SIGUSR1 are ignored here: a scheduler
// signals every rank at once, and rank 0, which decides the stop, needs the workers to finish
// their current episodes so that the snapshot holds them.
namespace erl2d::mpi {

class Session;

// Returns when rank 0 says stop. RuntimeError when rank 0 is silent for `timeout_s` seconds
// (lost: the caller aborts the job).
void serve_evaluations(Session& session, int threads, double timeout_s);

}  // namespace erl2d::mpi
