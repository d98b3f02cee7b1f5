// What a thread pays to write particles the other thread has just read (issue 15): a kick-like
// loop over 10,244 particles (the dam break's count), statically split between the threads, after
// each thread has read a band of `band` particles from the other's half (the neighbours across
// the edge of its range, as the pair sums read them). Prints the kick's time per pass.
//   g++ -O3 -march=native -fopenmp studies/parallel/coherence.cpp -o /tmp/coherence
//   for b in 0 100 1000 3000; do OMP_NUM_THREADS=2 /tmp/coherence 10244 $b; done; OMP_NUM_THREADS=1 /tmp/coherence 10244 0
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: coherence PARTICLES BAND\n");
    return 2;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10), band = std::strtoul(argv[2], nullptr, 10);
  if (band > n / 2) {
    std::fprintf(stderr, "BAND must be at most PARTICLES / 2\n");
    return 2;
  }
  std::vector<double> x(2 * n, 1), v(2 * n, 1), a(2 * n, 1), vh(2 * n), r(n, 1), dr(n, 1), rh(n);
  const int passes = 3000;
  double kick = 0, sink = 0;
  for (int it = 0; it < passes; ++it) {
    const double t0 = omp_get_wtime();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      rh[i] = r[i] + 1e-6 * dr[i];
      r[i] = rh[i] + 1e-6 * dr[i];
      for (int d = 0; d < 2; ++d) {
        vh[2 * i + d] = v[2 * i + d] + 1e-6 * a[2 * i + d];
        x[2 * i + d] += 1e-6 * vh[2 * i + d];
        v[2 * i + d] = vh[2 * i + d] + 1e-6 * a[2 * i + d];
      }
    }
    kick += omp_get_wtime() - t0;
    // Thread 0 reads [n/2, n/2 + band) of thread 1's half, thread 1 reads [n/2 - band, n/2).
#pragma omp parallel reduction(+ : sink)
    {
      const std::size_t mid = n / 2;
      const bool first = omp_get_thread_num() == 0;
      if (omp_get_num_threads() == 2)
        for (std::size_t i = first ? mid : mid - band; i < (first ? mid + band : mid); ++i) sink += x[2 * i] + v[2 * i] + r[i];
    }
  }
  std::printf("particles=%zu band=%zu threads=%d kick %.1f us per pass (%g)\n", n, band, omp_get_max_threads(),
              kick / passes * 1e6, sink > 0 ? 1.0 : 0.0);
  return 0;
}
