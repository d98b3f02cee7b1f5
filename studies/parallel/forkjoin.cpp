// What a parallel region and a barrier cost on this machine (issue 15): the time per empty
// region (a fork and a join), per barrier inside one region, and per region with a max
// reduction, on however many threads OMP_NUM_THREADS gives.
//   g++ -O2 -fopenmp studies/parallel/forkjoin.cpp -o /tmp/forkjoin && OMP_NUM_THREADS=2 /tmp/forkjoin
#include <omp.h>

#include <cstdio>

volatile int sink = 0;  // written in each region, so the compiler keeps the region

int main() {
  const int n = 200000;
  for (int rep = 0; rep < 3; ++rep) {
    const double t0 = omp_get_wtime();
    for (int k = 0; k < n; ++k) {
#pragma omp parallel
      sink = omp_get_thread_num();
    }
    const double t1 = omp_get_wtime();
#pragma omp parallel
    for (int k = 0; k < n; ++k) {
#pragma omp barrier
    }
    const double t2 = omp_get_wtime();
    double m = 0;
    for (int k = 0; k < n; ++k) {
#pragma omp parallel reduction(max : m)
      m = m > k ? m : k;
    }
    const double t3 = omp_get_wtime();
    std::printf("region (fork and join) %.2f us, barrier %.2f us, region with a max reduction %.2f us (max %g)\n",
                (t1 - t0) / n * 1e6, (t2 - t1) / n * 1e6, (t3 - t2) / n * 1e6, m);
  }
}
