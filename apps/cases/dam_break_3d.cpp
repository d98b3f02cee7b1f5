// SPHERIC Test 2, the 3D dam break against a box: `dam_break_3d [CASE.toml] [--out DIR] [--set key=value]...`.
// Without a case file it runs the embedded default (data/cases/dam_break_3d.toml written out:
// tank 3.22 x 1 x 1 m, column 1.228 m x 0.55 m against the right wall, box 0.161 x 0.403 x 0.161 m
// from x = 0.6635 m, dx = 0.04 m, dynamic walls, to t = 6 s); `dam_break_3d --help` lists every key.
#include "cases/dam_break_3d_case.hpp"

int main(int argc, char** argv) { return sph::app::run_case(sph::app::dam_break_3d_case(), argc, argv); }
