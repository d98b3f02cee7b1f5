#pragma once
/// What a run spread over several processes (ranks, each with its own part of the domain:
/// sph/distribution.hpp) needs of its communication layer, without naming it: libsph builds and
/// runs without MPI, and a run on one process takes SingleProcess. The MPI layer is
/// sph/mpi_collective.hpp (built with -DSPH_MPI=ON).
///
/// Every call is collective: every rank makes it, in the same order, from the thread that
/// started the process (MPI_THREAD_FUNNELED), never inside an OpenMP region.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace sph {

class Collective {
 public:
  virtual ~Collective() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Element-wise maximum over the ranks, in place: the same on every rank (a max is exact).
  virtual void max(std::span<double> values) = 0;
  /// Element-wise sum over the ranks, in place, added in rank order 0, 1, ... on every rank, so
  /// every rank holds the same bits and a rerun on as many ranks gives them again.
  virtual void sum(std::span<double> values) = 0;
  /// Each rank sends to[q] to rank q (to.size() == size()); returns what each rank sent to this
  /// one, indexed by the sender.
  virtual std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& to) = 0;
  /// `text` of rank `root`, on every rank.
  virtual std::string broadcast(const std::string& text, int root) = 0;
};

/// One process: every reduction is the value itself.
class SingleProcess final : public Collective {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void max(std::span<double>) override {}
  void sum(std::span<double>) override {}
  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& to) override { return to; }
  std::string broadcast(const std::string& text, int) override { return text; }
};

/// The ranks this process was started on (docs/parallel.md), for a program of one's own (the
/// examples, the Python module; the case apps do the same): MPI_COMM_WORLD where the library was
/// built with -DSPH_MPI=ON and mpirun or srun started more than one rank (MPI then started on
/// the first call, for the process's lifetime); else null, one process. Hand it to
/// Simulation::distribute before initialize, and write output from rank 0 only.
std::shared_ptr<Collective> launched_ranks();

}  // namespace sph
