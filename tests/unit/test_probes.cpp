// Probes: the pressures at many points in one pass are, point by point and on any number of
// threads, the bits of a plain scan over the fluid particles at each point.
#include <catch2/catch.hpp>

#include <sph/probes.hpp>

#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

struct ThreadCountGuard {
  int saved = omp_get_max_threads();
  ~ThreadCountGuard() { omp_set_num_threads(saved); }
};

// The Shepard sum of probe_pressure, point by point in the particles' order.
sph::Real scan(const sph::ParticleSet<2>& P, const sph::Kernel<2>& kernel, const sph::Vec<2>& point) {
  const sph::Real r2max = kernel.support_radius() * kernel.support_radius();
  sph::Real num = 0, den = 0;
  for (std::size_t j = 0; j < P.size(); ++j) {
    if (P.kind[j] != sph::Kind::fluid) continue;
    const sph::Real r2 = (P.x[j] - point).squaredNorm();
    if (r2 >= r2max) continue;
    const sph::Real w = kernel.W(std::sqrt(r2)) * P.m[j] / P.rho[j];
    num += P.p[j] * w;
    den += w;
  }
  return den > 0 ? num / den : sph::Real(0);
}

}  // namespace

TEST_CASE("probes: probe_pressures equals a scan at each point, on 1, 2 and 3 threads", "[probes]") {
  ThreadCountGuard guard;
  const sph::Real dx = sph::Real(0.01);
  const sph::Kernel<2> kernel(sph::KernelType::wendland_c2, sph::Real(1.3) * dx);
  // A jittered block of fluid with a row of wall particles, random pressures and densities.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  sph::ParticleSet<2> P;
  for (int a = 0; a < 40; ++a)
    for (int b = 0; b < 30; ++b) {
      const sph::Vec<2> x((a + u(rng)) * dx, (b + u(rng)) * dx);
      const std::size_t i = P.add(x, sph::Vec<2>::Zero(), sph::Real(1000 + 20 * u(rng)), dx * dx * 1000,
                                  b == 0 ? sph::Kind::dynamic : sph::Kind::fluid, b == 0 ? 0 : -1);
      P.p[i] = sph::Real(5000 * (1 + u(rng)));
    }
  // Points inside, at the edge and outside the fluid (no fluid in reach: 0).
  std::vector<sph::Vec<2>> points;
  for (int k = 0; k < 23; ++k) points.emplace_back(sph::Real(0.02 * k), sph::Real(0.013 * k));
  points.emplace_back(sph::Real(5), sph::Real(5));
  std::vector<sph::Real> expected;
  for (const auto& q : points) expected.push_back(scan(P, kernel, q));
  CHECK(expected.back() == 0);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const auto got = sph::probe_pressures<2>(P, kernel, points);
    REQUIRE(got.size() == points.size());
    std::size_t differ = 0;
    for (std::size_t q = 0; q < points.size(); ++q) differ += got[q] != expected[q];
    INFO(threads << " threads");
    CHECK(differ == 0);
    CHECK(sph::probe_pressure<2>(P, kernel, points[5]) == expected[5]);
    // Each thread over its range of a split weighted like the steps' (the fluid heavier): the
    // same bits.
    sph::WorkSplit split;
    split.balance(P.size(), threads, [&](std::size_t i) { return P.kind[i] == sph::Kind::fluid ? 25 : 1; });
    const auto by_split = sph::probe_pressures<2>(P, kernel, points, split);
    differ = 0;
    for (std::size_t q = 0; q < points.size(); ++q) differ += by_split[q] != expected[q];
    CHECK(differ == 0);
  }
}
