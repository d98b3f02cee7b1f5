#pragma once
/// MPI_COMM_WORLD as a Collective (sph/collective.hpp). Present when the library was built with
/// -DSPH_MPI=ON (then SPH_HAVE_MPI is defined for every target that links sph::sph).
#include <sph/collective.hpp>

#include <memory>

namespace sph {

/// Starts MPI for the process's lifetime (MPI_Init_thread with MPI_THREAD_FUNNELED: the OpenMP
/// threads inside each rank never call MPI), once however many are made, and ends it at the
/// process's exit (MPI_Finalize). Made first thing in main. Throws std::runtime_error if MPI
/// cannot give FUNNELED.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// Whether the process was started by mpirun (or srun) with more than one rank.
  bool parallel() const;
};

/// The ranks of MPI_COMM_WORLD (an MpiSession must be alive).
std::shared_ptr<Collective> mpi_world();

/// Ends every rank of the job with `code` (MPI_Abort): for an error seen on one rank only, which
/// the others would wait for forever.
[[noreturn]] void mpi_abort(int code);

}  // namespace sph
