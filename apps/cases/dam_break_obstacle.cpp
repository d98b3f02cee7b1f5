// Dam break against a sharp-edged obstacle: `dam_break_obstacle [CASE.toml] [--out DIR] [--set key=value]...`.
// Without a case file it runs the embedded default (Ho = 0.5 m: tank 5 m x 4 m, column 1.5 m x
// 1.2 m, obstacle with its 45-degree face from (2.5, 0.5) to (3, 0), dx = 0.01 m, c0 = 100 m/s (the paper: 50), to
// t = 1.7 s); `dam_break_obstacle --help` lists every key.
#include "cases/dam_break_obstacle_case.hpp"

int main(int argc, char** argv) {
  return sph::app::run_case(sph::app::dam_break_obstacle_case(), argc, argv);
}
