// Simulation::add_body refuses a body that overlaps a wall or another body (issue 17, item 2:
// "a body overlapping a wall or another body" ends in a message naming both, not in a run whose
// particles start inside a solid).
#include <catch2/catch.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <stdexcept>
#include <string>

namespace {

using sph::Real;
using sph::Vec;

sph::Settings<2> settings() {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  return s;
}

std::string overlap_message(const std::string& treatment, Vec<2> second_centre) {
  sph::Simulation<2> sim(settings());
  const Real dx = sim.settings().dx;
  sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment),
                   sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(1, 1), 3 * dx));
  sph::RigidPose<2> pose;
  pose.centre = Vec<2>(0.5, 0.5);
  sim.add_body("disc A", sph::make_boundary_treatment<2>(treatment), sph::circle_solid(pose.centre, 0.1, dx), pose);
  pose.centre = second_centre;
  try {
    sim.add_body("disc B", sph::make_boundary_treatment<2>(treatment), sph::circle_solid(pose.centre, 0.1, dx), pose);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("add_body refuses a body overlapping another body or a wall, and names both", "[simulation][input]") {
  const std::string treatment = GENERATE(std::string("dynamic"), std::string("coupled_dynamic"));
  INFO("treatment " << treatment);
  // Discs of radius 0.1 m: centres 0.15 m apart overlap by 0.05 m = 5 dx.
  const std::string body_body = overlap_message(treatment, Vec<2>(0.65, 0.5));
  INFO(body_body);
  CHECK(body_body.find("'disc B'") != std::string::npos);
  CHECK(body_body.find("'disc A'") != std::string::npos);
  CHECK(body_body.find("overlaps") != std::string::npos);
  // Through the right wall (x = 1): the disc reaches x = 1.05.
  const std::string body_wall = overlap_message(treatment, Vec<2>(0.95, 0.2));
  INFO(body_wall);
  CHECK(body_wall.find("'disc B'") != std::string::npos);
  CHECK(body_wall.find("'tank'") != std::string::npos);
  // Apart (0.25 m between centres, 0.05 m of water between the discs), and touching the floor
  // (surface on surface): accepted.
  CHECK(overlap_message(treatment, Vec<2>(0.75, 0.5)).empty());
  CHECK(overlap_message(treatment, Vec<2>(0.2, 0.1)).empty());
}
