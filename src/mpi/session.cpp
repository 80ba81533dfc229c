#include "mpi/session.h"

#include <fmt/format.h>
#include <mpi.h>

#include <cstdlib>

#include "core/error.h"

namespace erl2d::mpi {

Session::Session() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    throw RuntimeError("--mpi: MPI_Init_thread failed");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw InputError(fmt::format("--mpi: {} gives thread level {}, erl2d needs MPI_THREAD_SERIALIZED ({})", library(),
                                 provided, static_cast<int>(MPI_THREAD_SERIALIZED)));
  }
  if (size_ < 2) {
    MPI_Finalize();
    throw InputError(
        "--mpi: this process is the only rank of its MPI job (started without mpirun, or with -n 1); start it as "
        "`mpirun -n N erl2d ... --mpi` with N >= 2: rank 0 runs the trials, ranks 1..N-1 evaluate");
  }
  // Failed calls return their error instead of ending the job, so erl2d can say what happened.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
}

Session::~Session() { MPI_Finalize(); }

std::string Session::library() const {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string s(text, static_cast<std::size_t>(length));
  const auto end = s.find_first_of(",\n");  // "Open MPI v4.1.4, package: ..." -> "Open MPI v4.1.4"
  return end == std::string::npos ? s : s.substr(0, end);
}

void Session::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this only satisfies [[noreturn]]
}

}  // namespace erl2d::mpi
