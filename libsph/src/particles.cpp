#include <sph/particles.hpp>

#include <algorithm>
#include <cassert>

namespace sph {

std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::fluid: return "fluid";
    case Kind::repulsive: return "repulsive";
    case Kind::ghost: return "ghost";
    case Kind::dynamic: return "dynamic";
  }
  return "unknown";
}

template <int D>
std::size_t ParticleSet<D>::add(const Vec<D>& pos, const Vec<D>& vel, Real density, Real mass,
                                Kind k, std::int32_t owner, const Vec<D>& wall_normal) {
  x.push_back(pos);
  v.push_back(vel);
  rho.push_back(density);
  p.push_back(0);
  m.push_back(mass);
  kind.push_back(k);
  body.push_back(owner);
  id.push_back(static_cast<std::uint32_t>(id.size()));
  normal.push_back(wall_normal);
  normal_body.push_back(wall_normal);
  x_body.push_back(pos);
  v_wall.push_back(k == Kind::fluid ? Vec<D>::Zero() : vel);
  return x.size() - 1;
}

template <int D>
void ParticleSet<D>::permute(const std::vector<std::uint32_t>& order, PermuteScratch<D>& scratch) {
  assert(order.size() == size());
  for (auto* a : {&x, &v, &normal, &normal_body, &x_body, &v_wall}) reorder(*a, order, scratch.vec);
  for (auto* a : {&rho, &p, &m}) reorder(*a, order, scratch.real);
  reorder(kind, order, scratch.kind);
  reorder(body, order, scratch.i32);
  reorder(id, order, scratch.u32);
}

template <int D>
std::size_t ParticleSet<D>::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

template struct ParticleSet<2>;
template struct ParticleSet<3>;

}  // namespace sph
