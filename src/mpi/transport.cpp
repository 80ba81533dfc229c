#include "mpi/transport.h"

#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <limits>
#include <thread>

#include "core/error.h"

namespace erl2d::mpi {
namespace {
constexpr int kTag = 7;  // every erl2d message; the kind travels inside
}

struct Transport::Pending {
  std::string bytes;           // kept alive until the send completes
  MPI_Request request = MPI_REQUEST_NULL;
};

Transport::Transport() = default;
Transport::~Transport() = default;

void Transport::send(int rank, const Message& m) {
  auto p = std::make_unique<Pending>();
  p->bytes = encode_message(m);
  if (p->bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw RuntimeError(fmt::format("a message to rank {} of {} bytes is over MPI's 2 GiB count", rank, p->bytes.size()));
  if (MPI_Isend(p->bytes.data(), static_cast<int>(p->bytes.size()), MPI_BYTE, rank, kTag, MPI_COMM_WORLD,
                &p->request) != MPI_SUCCESS)
    throw RuntimeError(fmt::format("cannot send a message to rank {} (MPI_Isend failed)", rank));
  pending_.push_back(std::move(p));
}

bool Transport::receive(int& from, Message& m) {
  int waiting = 0;
  MPI_Status status;
  if (MPI_Iprobe(MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &waiting, &status) != MPI_SUCCESS)
    throw RuntimeError("MPI_Iprobe failed");
  if (!waiting) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  from = status.MPI_SOURCE;
  if (MPI_Recv(bytes.data(), count, MPI_BYTE, from, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) != MPI_SUCCESS)
    throw RuntimeError(fmt::format("cannot receive a message from rank {} (MPI_Recv failed)", from));
  m = decode_message(bytes, fmt::format("a message from rank {}", from));
  return true;
}

void Transport::progress() {
  std::erase_if(pending_, [](const std::unique_ptr<Pending>& p) {
    int done = 0;
    MPI_Test(&p->request, &done, MPI_STATUS_IGNORE);
    return done != 0;
  });
}

bool Transport::flush(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (progress(); !pending_.empty(); progress()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace erl2d::mpi
