#pragma once
/// What a run spread over several processes (ranks, each with its own part of the domain:
/// sph/distribution.hpp) needs of its communication layer, without naming it: libsph builds and
/// runs without MPI, and a run on one process takes SingleProcess. The MPI layer is
/// sph/mpi_collective.hpp (built with -DSPH_MPI=ON).
///
/// Every call is collective: every rank makes it, in the same order, from the thread that
/// started the process (MPI_THREAD_FUNNELED), never inside an OpenMP region.
#include <cstddef>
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

}  // namespace sph
