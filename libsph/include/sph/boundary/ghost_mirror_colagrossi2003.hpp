#pragma once
/// Mirrored ghost particles (Colagrossi & Landrini 2003), the conventional ghost treatment of the
/// paper's section 3.3, eq (12): every fluid particle i within the kernel support 2h of a straight
/// wall has a ghost g at its mirror image across the wall,
///   x_g = 2 x_w - x_i,   rho_g = rho_i,   m_g = m_i,
///   p_g = max(0, p_i + rho_i (g - a_w) . (x_g - x_i))   (the hydrostatic step across the wall;
///         the paper's p_g = p_i imposes dp/dn = 0 where the normal momentum equation gives
///         rho (g - a_w) . n, and lets gravity press the first row into a floor),
///   free slip: v_g,t = v_i,t, v_g,n = -v_i,n;   no slip: v_g = -v_i,
/// velocities relative to the wall's own (v_g = v_wall + mirrored (v_i - v_wall) on a moving wall).
/// Near a corner where two walls meet at a right angle a particle within 2h of both also gets the
/// image across both (the point reflection through the corner), so the corner's quadrant is filled.
/// The ghosts enter the fluid's sums like fluid particles; nothing else keeps fluid out.
///
/// The ghosts follow the fluid: they are assigned before every neighbour search and moved with
/// their fluid particles at every stage. At a search each fluid particle within 2h + s/2 of a
/// wall (s the list's Verlet skin, Settings::neighbour_skin of the support) gets an image slot;
/// at every stage an image is active (the fluid particle's mass) only where eq (12)'s condition
/// holds now (within 2h, its foot on the wall, the image inside the solid), else inert. A fluid
/// particle that comes within 2h between two searches moved less than s/2 since the last one, so
/// it has its slot, and a ghost moves as far as its fluid particle (a mirror keeps lengths): the
/// list with the skin stays valid, and the sums are those of images made afresh every stage. On
/// a moving body the ghost also moves with the wall, which the skin's test does not bound: there
/// the list is rebuilt every step. The treatment lays a fixed pool of slots (lattices of the
/// wall's support depth, a quarter more than a wall under fluid at rest density needs); a slot
/// without an active image has zero mass, so it is inert in every sum. More fluid particles near
/// a wall than slots is an error, reported with the wall's name.
///
/// Walls are the straight edges of the solid's 2D outlines (box tanks, polygons). An image that
/// falls outside the solid (at a corner that points into the fluid, or any corner that is not a
/// right angle) is not made: such walls see fewer ghosts there. 2D only.
#include <sph/boundary/boundary_treatment.hpp>
#include <sph/geometry.hpp>

#include <vector>

namespace sph {

template <int D>
class GhostMirrorBoundary final : public BoundaryTreatment<D> {
 public:
  /// image_contact: each fluid particle closer to a wall than dx/2 is also pushed off it by the
  /// contact form of the soft repulsive force (eq 15 less its value at dx) from its own image,
  /// which is then closer than dx: the pair's pressure force vanishes as the two meet at the wall
  /// (grad W -> 0 as r -> 0), and this spring is what is left to stop a particle pushed there.
  /// Zero for fluid at rest, whose first row is dx/2 from the wall (its image dx away).
  explicit GhostMirrorBoundary(bool no_slip, bool image_contact = false)
      : no_slip_(no_slip), image_contact_(image_contact) {}
  std::string_view name() const override { return "ghost_mirror"; }
  void lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings, std::int32_t body,
                     ParticleSet<D>& particles) override;
  bool in_fluid_sums(Kind k) const override { return k == Kind::ghost; }
  // Each image from its fluid particle, which over several ranks may be a copy: an image within
  // 2h of a fluid particle mirrors one within 2h sqrt(2) of it, beside a wall (both within 2h of
  // it) as at a corner (both within the 2h square at the corner), so one support deeper.
  int virtual_depth() const override { return 1; }
  /// Never: a fluid particle in tension and its own image (p_g = p_i) would draw each other
  /// together across the wall; in the dam break particles crossed with the tension in the mirror
  /// pairs and none without (studies/near_wall/results.md, "Keeping the fluid out of the
  /// pressure-only walls").
  bool fluid_tension_enters() const override { return false; }
  void before_neighbour_search(StageContext<D>& ctx) override;
  /// On a body (see the class comment); on a fixed wall the slots reach s/2 beyond the support.
  bool searches_every_step(bool on_body) const override { return on_body; }
  /// Its slots are a pool of the boundary's particles handed to fluid particles: over several
  /// ranks each rank keeps the whole pool and hands it to the fluid it holds.
  bool slots_per_rank() const override { return true; }
  void initialize(StageContext<D>& ctx) override { update_virtual(ctx); }
  void update_virtual(StageContext<D>& ctx) override;
  void add_fluid_forces(StageContext<D>& ctx) override;

  /// One straight wall: a point on it, its unit tangent and length, and its unit normal into the
  /// fluid (as laid: the body at its initial pose).
  struct Wall {
    Vec<D> a, t, n;
    Real length;
  };
  /// A ghost's source: the fluid particle and the walls it is mirrored across (second = -1 for a
  /// single mirror).
  struct Image {
    std::uint32_t fluid;
    int first, second;
  };

 private:
  /// The walls at the body's current pose (the laid ones for a fixed wall).
  std::vector<Wall> current_walls(const StageContext<D>& ctx) const;
  /// The position and the unit normal of the image described by `image`.
  Vec<D> image_position(const std::vector<Wall>& walls, const Image& image, const Vec<D>& x) const;
  bool inside_solid(const StageContext<D>& ctx, const Vec<D>& x) const;
  /// Whether x is less than `reach` from wall w and more than `overhang` behind it, with its foot
  /// on the wall's segment extended by `overhang` at each end (a single image), or so placed
  /// against both walls (a corner's image). Overhang 0 is eq (12)'s condition.
  bool near_wall(const Wall& w, const Vec<D>& x, Real reach, Real overhang) const;
  bool near_corner(const Wall& w1, const Wall& w2, const Vec<D>& x, Real reach, Real overhang) const;
  /// How far beyond eq (12)'s reach a search gives slots: half the list's skin.
  static Real margin(const Settings<D>& settings);

  bool no_slip_;
  bool image_contact_;
  SolidGeometry<D> solid_;
  std::vector<Wall> walls_;
  std::vector<std::pair<int, int>> corners_;  ///< pairs of walls meeting at a right angle
  std::vector<Image> images_;                 ///< source of slot k (members order), since the last search
  std::vector<std::uint8_t> active_;          ///< whether image k holds eq (12)'s condition at this stage
  std::vector<std::vector<Image>> thread_images_;  ///< each thread's images at a search, in its range's order
  std::string owner_;
};

extern template class GhostMirrorBoundary<2>;
extern template class GhostMirrorBoundary<3>;

}  // namespace sph
