// Water entry of a cylinder: `water_entry [CASE.toml] [--out DIR] [--set key=value]...`.
// Without a case file it runs the embedded default (water 2.0 m x 0.5 m, cylinder D = 0.11 m of
// density 1000 kg/m^3 entering at 2.955 m/s, dx = 5 mm, to t = 0.26 s); `water_entry --help` lists
// every key. At the end it prints the RMS error of depth/D against Sun et al. (2018)'s SPH curve.
#include "cases/water_entry_case.hpp"

int main(int argc, char** argv) { return sph::app::run_case(sph::app::water_entry_case(), argc, argv); }
