/* Where two threads wait (issue 15): an LD_PRELOAD library that wraps libgomp's GOMP_parallel
 * and reports, for every parallel region of a run, how many times it ran, its wall time, and the
 * time each of the first two threads spent in its body (the rest of the wall time is the fork,
 * the join and the wait for the slower thread). Nothing in the program changes but the timers.
 *   gcc -O2 -shared -fPIC -fopenmp studies/parallel/regions.c -o /tmp/regions.so -ldl
 *   studies/parallel/regions.sh BUILD OUT        (the dam break on 2 threads)
 * Output, one line per region, slowest first: calls, wall s, thread 0 s, thread 1 s, library and
 * offset (regions.sh turns these into the outlined function's name); then the totals. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <omp.h>
#include <stdio.h>
#include <time.h>

#define MAX_REGIONS 256
static void* region_fn[MAX_REGIONS];
static long calls[MAX_REGIONS];
static double wall[MAX_REGIONS], body[MAX_REGIONS][2];
static int regions = 0;

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

struct call {
  void (*fn)(void*);
  void* data;
  int k;
};

static void timed_body(void* p) {
  struct call* c = (struct call*)p;
  const int t = omp_get_thread_num();
  const double a = now();
  c->fn(c->data);
  if (t < 2) body[c->k][t] += now() - a; /* each thread its own slot */
}

typedef void (*gomp_parallel_t)(void (*)(void*), void*, unsigned, unsigned);

void GOMP_parallel(void (*fn)(void*), void* data, unsigned threads, unsigned flags) {
  static gomp_parallel_t real = 0;
  if (!real) real = (gomp_parallel_t)dlsym(RTLD_NEXT, "GOMP_parallel");
  int k = 0;
  while (k < regions && region_fn[k] != (void*)fn) ++k;
  if (k == regions && regions < MAX_REGIONS) region_fn[regions++] = (void*)fn;
  if (k >= MAX_REGIONS) {
    real(fn, data, threads, flags);
    return;
  }
  ++calls[k];
  struct call c = {fn, data, k};
  const double a = now();
  real(timed_body, &c, threads, flags);
  wall[k] += now() - a;
}

__attribute__((destructor)) static void report(void) {
  double w = 0, t0 = 0, t1 = 0;
  long n = 0;
  for (int k = 0; k < regions; ++k) {
    Dl_info info;
    dladdr(region_fn[k], &info);
    fprintf(stderr, "%10ld %9.4f %9.4f %9.4f %s %lx\n", calls[k], wall[k], body[k][0], body[k][1],
            info.dli_fname ? info.dli_fname : "?", (unsigned long)((char*)region_fn[k] - (char*)info.dli_fbase));
    w += wall[k];
    t0 += body[k][0];
    t1 += body[k][1];
    n += calls[k];
  }
  fprintf(stderr, "TOTAL %ld %9.4f %9.4f %9.4f\n", n, w, t0, t1);
}
