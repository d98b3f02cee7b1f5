#pragma once
/// Repulsive boundary particles with the Lennard-Jones force (Monaghan 1994, "Simulating free
/// surface flows with SPH", J Comput Phys 110:399; the paper's eq 10 and section 3.1).
///
/// One line of particles on the boundary, which do not enter the fluid's sums; a fluid particle
/// closer than r0 to one of them is pushed away with
///   PB_ij = D [(r0/r)^n1 - (r0/r)^n2] x_ij / r^2   for r <= r0,   n1 = 12, n2 = 4,
/// an acceleration. r0 = dx; D, of the order of the largest velocity squared, is the option
/// `lj_strength` [m^2/s^2]. The line stands dx/2 inside the solid, one spacing from the fluid's
/// first row, where the force starts at zero.
#include <sph/boundary/boundary_treatment.hpp>

namespace sph {

template <int D>
class RepulsiveLJBoundary final : public BoundaryTreatment<D> {
 public:
  explicit RepulsiveLJBoundary(Real strength) : strength_(strength) {}
  std::string_view name() const override { return "repulsive_lj"; }
  void lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings, std::int32_t body,
                     ParticleSet<D>& particles) override;
  bool in_fluid_sums(Kind) const override { return false; }
  int virtual_depth() const override { return 0; }  // not in the sums; the force reads positions
  void add_fluid_forces(StageContext<D>& ctx) override;

 private:
  Real strength_;
};

extern template class RepulsiveLJBoundary<2>;
extern template class RepulsiveLJBoundary<3>;

}  // namespace sph
