// MPI_COMM_WORLD as a Collective (sph/mpi_collective.hpp). Compiled with -DSPH_MPI=ON only.
#include <sph/mpi_collective.hpp>

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace sph {

namespace {

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(length)));
}

/// How long a rank waits for the others in one call before it takes them for hung or dead:
/// SPH_RANK_TIMEOUT seconds (docs/parallel.md), 300 by default.
double rank_timeout() {
  const char* text = std::getenv("SPH_RANK_TIMEOUT");
  if (!text) return 300;
  char* end = nullptr;
  const double t = std::strtod(text, &end);
  return end != text && t > 0 ? t : 300;
}

class MpiWorld final : public Collective {
 public:
  MpiWorld() : timeout_(rank_timeout()) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void max(std::span<double> values) override {
    if (values.empty()) return;
    MPI_Request r;
    check(MPI_Iallreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX,
                         MPI_COMM_WORLD, &r),
          "MPI_Iallreduce (max)");
    wait(&r, 1, "a maximum over the ranks");
  }

  void sum(std::span<double> values) override {
    // MPI_Allreduce may add in any order (and in another on another rank count or network); the
    // values of every rank gathered and added in rank order give the same bits everywhere.
    if (values.empty()) return;
    const auto n = values.size();
    std::vector<double> all(n * static_cast<std::size_t>(size_));
    MPI_Request r;
    check(MPI_Iallgather(values.data(), static_cast<int>(n), MPI_DOUBLE, all.data(), static_cast<int>(n), MPI_DOUBLE,
                         MPI_COMM_WORLD, &r),
          "MPI_Iallgather (sum)");
    wait(&r, 1, "a sum over the ranks");
    for (std::size_t k = 0; k < n; ++k) {
      double s = 0;
      for (std::size_t r = 0; r < static_cast<std::size_t>(size_); ++r) s += all[r * n + k];
      values[k] = s;
    }
  }

  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& to) override {
    const auto ranks = static_cast<std::size_t>(size_);
    if (to.size() != ranks) throw std::invalid_argument("Collective::exchange: one buffer per rank expected");
    std::vector<long long> sent(ranks), got(ranks);
    for (std::size_t q = 0; q < ranks; ++q) sent[q] = static_cast<long long>(to[q].size());
    MPI_Request r;
    check(MPI_Ialltoall(sent.data(), 1, MPI_LONG_LONG, got.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD, &r),
          "MPI_Ialltoall (sizes)");
    wait(&r, 1, "the sizes of the particles' exchange");
    // Point to point, every receive posted before any send, so no order of the ranks can wait
    // on another (MPI_Alltoallv counts are int: a halo may pass 2 GiB on a large subdomain).
    std::vector<std::vector<std::byte>> from(ranks);
    std::vector<MPI_Request> requests;
    requests.reserve(2 * ranks);
    for (std::size_t q = 0; q < ranks; ++q) {
      from[q].resize(static_cast<std::size_t>(got[q]));
      if (got[q] == 0) continue;
      requests.emplace_back();
      check(MPI_Irecv(from[q].data(), static_cast<int>(got[q]), MPI_BYTE, static_cast<int>(q), 7, MPI_COMM_WORLD,
                      &requests.back()),
            "MPI_Irecv");
    }
    for (std::size_t q = 0; q < ranks; ++q) {
      if (sent[q] == 0) continue;
      requests.emplace_back();
      check(MPI_Isend(to[q].data(), static_cast<int>(sent[q]), MPI_BYTE, static_cast<int>(q), 7, MPI_COMM_WORLD,
                      &requests.back()),
            "MPI_Isend");
    }
    wait(requests.data(), static_cast<int>(requests.size()), "the particles' exchange");
    return from;
  }

  std::string broadcast(const std::string& text, int root) override {
    long long n = static_cast<long long>(text.size());
    MPI_Request r;
    check(MPI_Ibcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD, &r), "MPI_Ibcast (size)");
    wait(&r, 1, "a message from another rank");
    std::string out = rank_ == root ? text : std::string(static_cast<std::size_t>(n), '\0');
    if (n > 0) {
      check(MPI_Ibcast(out.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD, &r), "MPI_Ibcast");
      wait(&r, 1, "a message from another rank");
    }
    return out;
  }

 private:
  /// Waits for the requests, giving the core away while the others are not there yet (a rank
  /// that spins would take the core from a rank or a process sharing it), and ends the job with a
  /// message when they take longer than the timeout: a hung or dead rank, never a silent hang.
  void wait(MPI_Request* requests, int count, const char* what) const {
    const double start = MPI_Wtime();
    for (long spins = 0;; ++spins) {
      int done = 0;
      check(MPI_Testall(count, requests, &done, MPI_STATUSES_IGNORE), "MPI_Testall");
      if (done) return;
      const double waited = MPI_Wtime() - start;
      if (waited > timeout_) {
        std::fprintf(stderr,
                     "error on rank %d of %d: waited %.0f s for the other ranks (%s): one of them is hung or has "
                     "died; ending the job (SPH_RANK_TIMEOUT = %.0f s)\n",
                     rank_, size_, waited, what, timeout_);
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, 1);
      }
      if (waited < 2e-3) std::this_thread::yield();
      else std::this_thread::sleep_for(std::chrono::microseconds(waited < 0.1 ? 50 : 1000));
    }
  }

  int rank_ = 0, size_ = 1;
  double timeout_ = 300;
};

}  // namespace

MpiSession::MpiSession(int& /*argc*/, char**& /*argv*/) {
  // Once per process, however many sessions it makes (a test that runs several cases in one
  // process), ended at its exit: MPI cannot start again once finalized. The command line is not
  // handed to MPI (mpirun passes what it needs through the environment), so an argv without its
  // terminating null, as a caller may build one, is never read past its end.
  int started = 0;
  MPI_Initialized(&started);
  if (started) return;
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI does not give MPI_THREAD_FUNNELED, which the OpenMP threads of a rank need");
  }
  // An error in a call returns a code (turned into an exception above) instead of ending the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  std::atexit([] {
    int finished = 0;
    MPI_Finalized(&finished);
    if (!finished) MPI_Finalize();
  });
}

MpiSession::~MpiSession() = default;

bool MpiSession::parallel() const {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size > 1;
}

std::shared_ptr<Collective> mpi_world() { return std::make_shared<MpiWorld>(); }

void mpi_abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

}  // namespace sph
