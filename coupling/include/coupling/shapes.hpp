#pragma once
/// Bullet shapes and SPH solids for coupled bodies.
///
/// 2D: a body is its outline extruded over a unit depth (|z| <= 0.5 m), so that mass and inertia
/// are per metre of depth: a circle is a btCylinderShapeZ, a convex polygon a btConvexHullShape.
/// Both are centred on the centre of mass, as Bullet requires of a body's shape.
///
/// 3D: a body is an ordinary Bullet shape (btBoxShape, btSphereShape, ...; mass in kg, inertia in
/// kg m^2, e.g. from the shape's calculateLocalInertia, exact for a box and a sphere) and its
/// solid a signed distance in the lab frame: box_solid and sphere_solid below, or any
/// sph::SolidGeometry<3>.
#include <sph/geometry.hpp>
#include <sph/rigid_motion.hpp>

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

/// 3D: the solid of the box of half extents `half` (in body axes) whose centre and orientation
/// are pose.centre and pose.rotation (body to lab), for CoupledBodies<3>::attach with the body
/// where it is now: the exact signed distance, positive inside (the box's in body coordinates,
/// pose.to_body(x)), and the lab box that bounds it. The same box as btBoxShape(half) at that
/// pose (Bullet keeps a box's extents and puts its margin inside them).
sph::SolidGeometry<3> box_solid(const sph::RigidPose<3>& pose, const sph::Vec<3>& half);

/// 3D: a solid ball of the given centre and radius (btSphereShape(radius)).
sph::SolidGeometry<3> sphere_solid(const sph::Vec<3>& centre, sph::Real radius);

}  // namespace coupling
