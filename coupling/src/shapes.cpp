#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <stdexcept>

namespace coupling {

std::unique_ptr<btCollisionShape> circle_shape(double radius) {
  if (!(radius > 0)) throw std::invalid_argument("circle_shape: radius must be positive");
  return std::make_unique<btCylinderShapeZ>(btVector3(radius, radius, 0.5));
}

PolygonMass polygon_mass(const sph::Polygon& poly) {
  // Shoelace formulas for the signed area and the first moments.
  double a = 0, cx = 0, cy = 0, j = 0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    const double cross = double(p.x()) * q.y() - double(q.x()) * p.y();
    a += cross;
    cx += (p.x() + q.x()) * cross;
    cy += (p.y() + q.y()) * cross;
    j += cross * (double(p.x()) * p.x() + double(p.x()) * q.x() + double(q.x()) * q.x() + double(p.y()) * p.y() +
                  double(p.y()) * q.y() + double(q.y()) * q.y());
  }
  a /= 2;
  if (a == 0) throw std::invalid_argument("polygon_mass: the polygon has no area");
  const double gx = cx / (6 * a), gy = cy / (6 * a);
  // j / 12 is the polar moment about the origin (signed like a); move it to the centroid.
  const double j_centroid = std::abs(j / 12) - std::abs(a) * (gx * gx + gy * gy);
  return {std::abs(a), sph::Vec<2>(sph::Real(gx), sph::Real(gy)), j_centroid};
}

std::unique_ptr<btCollisionShape> polygon_shape(const sph::Polygon& poly, double margin) {
  const std::size_t n = poly.size();
  if (n < 3) throw std::invalid_argument("polygon_shape: fewer than 3 vertices");
  // Convex when every turn has the same sign.
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const sph::Vec<2> e1 = poly[(i + 1) % n] - poly[i], e2 = poly[(i + 2) % n] - poly[(i + 1) % n];
    const double turn = double(e1.x()) * e2.y() - double(e1.y()) * e2.x();
    if (turn == 0) continue;
    const int s = turn > 0 ? 1 : -1;
    if (sign != 0 && s != sign)
      throw std::invalid_argument("polygon_shape: the polygon is not convex (use a btCompoundShape of convex parts)");
    sign = s;
  }
  auto shape = std::make_unique<btConvexHullShape>();
  for (const auto& p : poly) {
    shape->addPoint(btVector3(p.x(), p.y(), -0.5), false);
    shape->addPoint(btVector3(p.x(), p.y(), 0.5), false);
  }
  shape->recalcLocalAabb();
  shape->setMargin(margin);
  return shape;
}

sph::SolidGeometry<3> box_solid(const sph::RigidPose<3>& pose, const sph::Vec<3>& half) {
  if (!(half.minCoeff() > 0)) throw std::invalid_argument("box_solid: every half extent must be positive");
  sph::SolidGeometry<3> s;
  const sph::Vec<3> centre = pose.centre;
  const sph::Mat<3> R = pose.rotation;
  // Distance in body coordinates r = R^T (x - c), where the box is [-half, half]; the rotation
  // keeps distances.
  s.signed_distance = [centre, R, half](const sph::Vec<3>& x) {
    return -sph::box_distance<3>(sph::Vec<3>(R.transpose() * (x - centre)), sph::Vec<3>(-half), half);
  };
  // The lab bounding box of the rotated box: its half extent along lab axis i is sum_j |R_ij| half_j.
  const sph::Vec<3> reach = R.cwiseAbs() * half;
  s.lo = centre - reach;
  s.hi = centre + reach;
  return s;
}

sph::SolidGeometry<3> sphere_solid(const sph::Vec<3>& centre, sph::Real radius) {
  if (!(radius > 0)) throw std::invalid_argument("sphere_solid: radius must be positive");
  sph::SolidGeometry<3> s;
  s.signed_distance = [centre, radius](const sph::Vec<3>& x) { return radius - (x - centre).norm(); };
  s.lo = centre - sph::Vec<3>::Constant(radius);
  s.hi = centre + sph::Vec<3>::Constant(radius);
  return s;
}

}  // namespace coupling
