#pragma once
/// The fluid's kinetic energy as a case's time series: energy.csv, column kinetic_energy,
/// sum over fluid particles of m |v|^2 / 2 [J; J/m in 2D, per metre of depth]. Still water
/// shows its decay after the start; the dam breaks show what the impact and the viscous terms
/// (artificial, laminar, turbulent) take from the flow.
#include "framework/runner.hpp"

#include <vector>

namespace sph::app {

template <int D>
TimeSeriesSpec<D> kinetic_energy_series() {
  return {"energy.csv", {"kinetic_energy"}, [](const Simulation<D>& sim) {
            const auto& P = sim.particles();
            double e = 0;
            for (std::size_t i = 0; i < P.size(); ++i)
              if (P.kind[i] == Kind::fluid) e += 0.5 * double(P.m[i]) * double(P.v[i].squaredNorm());
            return std::vector<double>{e};
          }};
}

}  // namespace sph::app
