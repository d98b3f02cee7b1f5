// The settling trial of studies/still_water/results.md ("Settled before the run"): the test pool
// (0.6 m x 0.3 m, dx = 0.02 m, still water's defaults) stepped RELAX s with every fluid velocity
// multiplied by (1 - DAMP) after each step, then RUN s left alone; prints KE and the interior's mean
// distance to the 6th neighbour. Build and run (after building build/):
//   g++ -std=c++20 -O2 -march=native -fopenmp -Ilibsph/include -I/usr/include/eigen3 \
//     studies/still_water/settle_trial.cpp -Lbuild/libsph -lsph -Wl,-rpath,$PWD/build/libsph -o /tmp/settle_trial
//   OMP_NUM_THREADS=1 /tmp/settle_trial 10 0.01 20; OMP_NUM_THREADS=1 /tmp/settle_trial 30 0.0002 20
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
using namespace sph;
double sixth(const ParticleSet<2>& P) {  // mean distance to the 6th neighbour, interior fluid, in dx
  std::vector<double> out;
  for (size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const auto& x = P.x[i];
    if (x.x() < 0.1 || x.x() > 0.5 || x.y() < 0.06 || x.y() > 0.22) continue;
    std::vector<double> d;
    for (size_t j = 0; j < P.size(); ++j) if (j != i && P.kind[j] == Kind::fluid) d.push_back((P.x[j] - x).norm());
    std::nth_element(d.begin(), d.begin() + 5, d.end());
    out.push_back(d[5]);
  }
  double s = 0; for (double v : out) s += v; return s / out.size() / 0.02;
}
int main(int argc, char** argv) {
  const double relax = atof(argv[1]), damp = atof(argv[2]), run = atof(argv[3]);
  Settings<2> s;
  s.dx = 0.02; s.h_over_dx = 1.33; s.kernel = KernelType::wendland_c2; s.eos.c0 = 40; s.alpha = 0.08;
  s.diffusion = DensityDiffusion::fourtakas; s.kernel_gradient_correction = true;
  const double L = 0.6, H = 0.3, Ht = 0.4;
  Simulation<2> sim(s);
  fill_box<2>(sim.particles(), s, Vec<2>(0, 0), Vec<2>(L, H));
  set_hydrostatic<2>(sim.particles(), s, H);
  sim.add_boundary("tank", make_boundary_treatment<2>(argc > 4 ? argv[4] : "dynamic"), box_tank<2>(Vec<2>(0, 0), Vec<2>(L, Ht), 3 * s.h()));
  sim.initialize();
  auto ke = [&] { double e = 0; const auto& P = sim.particles(); for (size_t i = 0; i < P.size(); ++i) if (P.kind[i] == Kind::fluid) e += 0.5 * P.m[i] * P.v[i].squaredNorm(); return e; };
  double next = 0;
  printf("start: 6th neighbour %.3f dx\n", sixth(sim.particles()));
  while (sim.time() < relax) {
    sim.step();
    auto& P = sim.particles();
    for (size_t i = 0; i < P.size(); ++i) if (P.kind[i] == Kind::fluid) P.v[i] *= (1 - damp);
    if (sim.time() >= next) { printf("relax t %.1f KE %.2e\n", sim.time(), ke()); next += 1; }
  }
  printf("after relaxing: 6th neighbour %.3f dx\n", sixth(sim.particles()));
  const double t0 = sim.time();
  double acc = 0; long n = 0; next = t0 + 1;
  while (sim.time() < t0 + run) {
    sim.step(); acc += ke(); ++n;
    if (sim.time() >= next) { printf("t %.1f KE(1 s mean) %.2e\n", sim.time() - t0, acc / n); acc = 0; n = 0; next += 1; }
  }
  printf("end: 6th neighbour %.3f dx\n", sixth(sim.particles()));
}
