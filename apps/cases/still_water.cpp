// Still water in a closed tank: `still_water [CASE.toml] [--set boundary=NAME] [--out DIR]`.
// Writes probes.csv (the bottom probe) and walls.csv (fluid inside walls, near-wall noise).
#include "cases/still_water_case.hpp"

int main(int argc, char** argv) { return sph::app::run_case(sph::app::still_water_case(), argc, argv); }
