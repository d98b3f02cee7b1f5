// Dam break against a vertical wall: `dam_break [CASE.toml] [--out DIR] [--set key=value]...`.
// Without a case file it runs the embedded default (tank 3.22 m x 1.8 m, column 1.2 m x 0.6 m,
// dx = 0.01 m, to t = 2.5 s); `dam_break --help` lists every key.
#include "cases/dam_break_case.hpp"

int main(int argc, char** argv) { return sph::app::run_case(sph::app::dam_break_case(), argc, argv); }
