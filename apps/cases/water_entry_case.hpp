#pragma once
/// Water entry of a cylinder (Liu, Shao & Chang 2012, section 5.3; Greenhow & Lin 1983): a
/// cylinder, coupled two-way with Bullet, enters still water at 2.955 m/s.
///
/// Time series: bodies.csv (t, body, x, y, angle, vx, vy, omega, fx, fy, torque: one row per
/// body; body is its number, 0 for the cylinder) and penetration.csv (t, depth: metres of the
/// cylinder's lowest point below the undisturbed free surface, H - (y_c - r), negative before
/// contact; t is the run's time, from the start). Figures: penetration.png (depth/D against
/// (t - t_contact) sqrt(g/D) beside Greenhow & Lin and Sun et al. 2018's SPH and BEM) and
/// fields.png at the paper's Figure 15 times.
#include "framework/runner.hpp"

#include <filesystem>
#include <vector>

namespace sph::app {

CaseDefinition<2> water_entry_case();

/// Sun et al. (2018)'s delta+-SPH penetration curve (data/experiments): t* = t sqrt(g/D) and
/// depth/D, sorted by t*.
struct PenetrationCurve {
  std::vector<double> t_star, depth_star;
  double at(double t_star) const;  ///< linear interpolation (clamped at the ends)
};
PenetrationCurve sun2018_sph_curve(const std::filesystem::path& data_dir);
/// The boundary element solution Sun et al. (2018) show beside it (to t* = 1.81).
PenetrationCurve sun2018_bem_curve(const std::filesystem::path& data_dir);

/// The time of first contact in a penetration.csv series: when the lowest point reaches the
/// undisturbed surface (depth 0), linearly interpolated between the last sample above it and the
/// first at or below it; the first sample's time when the series starts at depth 0 (body.gap = 0).
/// Throws std::invalid_argument when the series starts below the surface (body.gap < 0) or never
/// reaches it.
double contact_time(const std::vector<double>& t, const std::vector<double>& depth);

/// RMS over the samples with t* = (t - contact_time) sqrt(g/D) in [0, t_star_max] of
/// (depth/D - Sun's depth/D), divided by Sun's depth/D at t_star_max: the figure of merit of
/// docs/water_entry.md and of the data README's table. Sun et al.'s curve starts at contact, so a body released
/// above the water (body.gap > 0) is compared from its contact on; with body.gap = 0 the contact
/// time is 0 and t* = t sqrt(g/D).
double penetration_rms_error(const std::vector<double>& t, const std::vector<double>& depth, double diameter,
                             const PenetrationCurve& reference, double t_star_max = 1.9, double g = 9.81);

}  // namespace sph::app
