// The ranks a process was started on (sph/collective.hpp): MPI_COMM_WORLD in a build with MPI
// and a launch over several ranks, else one process.
#include <sph/collective.hpp>

#ifdef SPH_HAVE_MPI
#include <sph/mpi_collective.hpp>
#endif

namespace sph {

std::shared_ptr<Collective> launched_ranks() {
#ifdef SPH_HAVE_MPI
  static int argc = 0;
  static char** argv = nullptr;
  static const MpiSession session(argc, argv);  // once; MPI ends at the process's exit
  if (session.parallel()) return mpi_world();
#endif
  return nullptr;
}

}  // namespace sph
