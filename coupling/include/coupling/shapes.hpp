#pragma once
/// Bullet shapes for 2D bodies, extruded over a unit depth (|z| <= 0.5 m) so that mass and inertia
/// are per metre of depth: a circle is a btCylinderShapeZ, a convex polygon a btConvexHullShape.
/// Both are centred on the centre of mass, as Bullet requires of a body's shape.
#include <sph/geometry.hpp>

#include <memory>

class btCollisionShape;

namespace coupling {

std::unique_ptr<btCollisionShape> circle_shape(double radius);

/// Area, centroid and polar second moment of area about the centroid (J = integral of r^2 dA)
/// of a simple polygon (either orientation). A body of density rho per unit depth has mass
/// rho area and moment of inertia about z rho J.
struct PolygonMass {
  double area;
  sph::Vec<2> centroid;
  double polar_moment;
};
PolygonMass polygon_mass(const sph::Polygon& poly);

/// A convex polygon given about its centroid (subtract polygon_mass(poly).centroid first); throws
/// std::invalid_argument for a non-convex one. Bullet's own inertia of a hull is that of its
/// bounding box: pass rho polygon_mass(poly).polar_moment to RigidWorld::create_body instead. `margin` is Bullet's collision margin, added
/// outside the hull [m].
std::unique_ptr<btCollisionShape> polygon_shape(const sph::Polygon& about_centroid, double margin = 0.001);

}  // namespace coupling
