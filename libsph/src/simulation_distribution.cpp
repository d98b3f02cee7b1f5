// Simulation over several ranks (Simulation::distribute, docs/parallel.md): the particles each
// rank owns, the halo of copies it holds of the others', the exchange that makes both afresh, and
// the refresh that renews the copies in their places while the neighbour list holds.
//
// Why a deep halo, made once per step: a step chains a few neighbour sums (a treatment fills its
// virtual particles from the fluid, the fluid sums over them and over itself, a predictor's second
// evaluation sums over what the first gave, a Shepard filter over the result). A rank that holds
// every particle within that chain's reach of its region computes its own particles exactly as
// one process does, copies included, and needs one exchange per step, not one per sum; the copies
// near the halo's edge come out wrong and are overwritten at the next step. A particle's record
// carries all it has (its fields, the rates a scheme carries into the next step, the scheme's own
// per-particle state, its wall-crossing flags), so the treatments and the schemes need not know.
#include <sph/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

/// Appends and reads a particle's record, field by field, as raw bytes.
struct Writer {
  std::vector<std::byte>& out;
  template <class T>
  void put(const T& value) {
    const auto at = out.size();
    out.resize(at + sizeof(T));
    std::memcpy(out.data() + at, &value, sizeof(T));
  }
};
/// Writes into bytes already in place (a record's, sized once), with no growth per field.
struct Cursor {
  std::byte* at;
  template <class T>
  void put(const T& value) {
    std::memcpy(at, &value, sizeof(T));
    at += sizeof(T);
  }
};
struct Reader {
  const std::byte* at;
  template <class T>
  T get() {
    T value;
    std::memcpy(static_cast<void*>(&value), at, sizeof(T));
    at += sizeof(T);
    return value;
  }
};

}  // namespace

template <int D>
void Simulation<D>::distribute(std::shared_ptr<Collective> ranks) {
  if (initialized_) throw std::logic_error("Simulation::distribute after initialize");
  if (!ranks) throw std::invalid_argument("Simulation::distribute: no ranks");
  for (const auto& b : boundaries_)
    if (!b.treatment->runs_distributed())
      throw std::invalid_argument("boundary '" + b.name + "': the treatment '" + std::string(b.treatment->name()) +
                                  "' does not run over several ranks yet; run it on one process");
  ranks_ = std::move(ranks);
  decomposition_ = Decomposition<D>(ranks_->size());
  slot_boundary_.assign(boundaries_.size(), 0);
  for (std::size_t b = 0; b < boundaries_.size(); ++b) slot_boundary_[b] = boundaries_[b].treatment->slots_per_rank() ? 1 : 0;
  // The crossing flags are kept by particle id, and a rank holds particles of any id.
  if (inside_body_.size() < particles_.size()) {
    inside_body_.resize(particles_.size(), 0);
    inside_recent_.resize(particles_.size(), 0);
  }
}

template <int D>
std::size_t Simulation<D>::owned_count() const {
  if (halo_.empty() && slot_boundary_.empty()) return particles_.size();
  std::size_t own = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) own += is_own(i) ? 1 : 0;
  return own;
}

namespace {

/// Supports of the chain of neighbour sums in one evaluation of the rates: the fluid's sums over
/// its neighbours, the deepest treatment's reach into the fluid behind its virtual particles,
/// and the eddy stress's own sum.
template <int D>
int per_evaluation(const std::vector<Boundary<D>>& boundaries, const Settings<D>& settings) {
  int reach = 0;
  for (const auto& b : boundaries) reach = std::max(reach, b.treatment->virtual_depth());
  return 1 + reach + (settings.turbulence != Turbulence::off ? 1 : 0);
}

}  // namespace

template <int D>
Real Simulation<D>::halo_width() const {
  const int depth = scheme_->evaluations_per_step() * per_evaluation(boundaries_, settings_) +
                    (settings_.shepard_interval > 0 ? 1 : 0);
  // A kept halo (halo_holds): an own particle and a particle of another rank each move up to
  // half a skin s after the halo was made, so two that were W + 2s apart then are W + s apart now;
  // twice the skin leaves a skin's room for a step that goes past its look-ahead.
  const Real kept = keeps_neighbour_list() ? 2 * settings_.neighbour_skin * kernel_.support_radius() : Real(0);
  return Real(depth) * kernel_.support_radius() + settings_.dx + kept;
}

template <int D>
Real Simulation<D>::rates_width() const {
  // The last evaluation's rates are read only at this rank's own particles (its copies' come
  // from their owners at the next step); each earlier one's out to the chains still ahead; the
  // Shepard filter reads the densities, and so the rates, of the neighbours; a loaded body's or
  // wall's reactions (body_reactions) pair its particles with their fluid neighbours' corrected
  // gradients, which the fluid's sums make. Where nothing reads a copy's sums, none is summed.
  bool loaded = false;
  for (const auto& b : boundaries_) loaded = loaded || b.rigid || settings_.wall_loads;
  const bool gradients_read = loaded && settings_.kernel_gradient_correction && settings_.kgc_walls;
  const int depth = (scheme_->evaluations_per_step() - 1) * per_evaluation(boundaries_, settings_) +
                    (settings_.shepard_interval > 0 ? 1 : 0) + (gradients_read ? 1 : 0);
  if (depth == 0) return Real(0);
  const Real kept = keeps_neighbour_list() ? 2 * settings_.neighbour_skin * kernel_.support_radius() : Real(0);
  return Real(depth) * kernel_.support_radius() + settings_.dx + kept;
}

template <int D>
void Simulation<D>::global_maxima(Real& v2, Real& a2) const {
  if (!ranks_) return;
  std::vector<double> m = {double(v2), double(a2)};
  ranks_->max(m);
  v2 = Real(m[0]);
  a2 = Real(m[1]);
}

template <int D>
void Simulation<D>::rebalance(bool first) {
  // The work of a particle in a step: a fluid particle's pairs in the sums, one for the others'
  // updates, and for every particle its share of the list's builds, the entries it scans at a
  // build times the builds per step so far (an entry of the list costs about a pair of the sums;
  // the walls, most of the particles in 3D, are listed too). Before the first list: the fluid's
  // pairs in a full support, about (2h/dx)^D pi-ish.
  const std::size_t n = particles_.size();
  const bool listed = grid_.size() == n;
  const Real reach = kernel_.support_radius() / settings_.dx;
  const double full = D == 2 ? 3.14 * reach * reach : 4.19 * reach * reach * reach;
  const double builds_per_step = step_ > 0 ? std::min(1.0, double(builds_) / double(step_)) : 0.0;
  std::vector<Vec<D>> x;
  std::vector<double> w;
  x.reserve(n);
  w.reserve(n);
  const int me = ranks_->rank(), size = ranks_->size();
  for (std::size_t i = 0; i < n; ++i) {
    // At the first cut every rank holds every particle: each gives its share of them.
    if (first ? static_cast<int>(i % static_cast<std::size_t>(size)) != me : is_halo(i)) continue;
    if (is_slot(i)) continue;  // every rank's own work, as its fluid near the walls
    x.push_back(particles_.x[i]);
    const bool fluid = particles_.kind[i] == Kind::fluid;
    const double entries = listed ? double(grid_.neighbours(i).size()) : 0.0;
    w.push_back((fluid ? 2.0 + (listed ? entries : full) : 1.0) + entries * builds_per_step);
  }
  // Hysteresis: a cut moves particles between ranks and costs about a step's work of its own (an
  // exchange and a list), while an imbalance e costs e of every step until the next look
  // (cut_interval steps): cut again where e exceeds the cut's share of those steps.
  if (!first && Decomposition<D>::imbalance(w, *ranks_) <= 1.0 + 1.0 / double(cut_interval)) return;
  decomposition_.bisect(x, w, *ranks_);
  cut_step_ = step_;
}

namespace detail {

/// What a particle's record holds beyond its fields: the scheme's saved arrays of k values per
/// particle, by name (an array of another length, a scalar or an empty history, stays where it
/// is). Every rank must agree on k, so it is the ranks' largest.
struct RecordLayout {
  std::map<std::string, std::vector<double>> arrays;  // the scheme's, as saved on this rank
  std::vector<std::string> names;
  std::vector<const std::vector<double>*> values;     // arrays[names[a]], looked up once
  std::vector<std::size_t> widths;
  std::size_t extra = 0;  // doubles per record for them
  bool carried = false;   // the rates the step starts from travel too
  template <int D>
  std::size_t bytes() const {
    return 1 + 7 * sizeof(Vec<D>) + 4 * sizeof(Real) + sizeof(Kind) + 2 * sizeof(std::int32_t) +
           sizeof(std::uint32_t) + sizeof(std::uint8_t) + extra * sizeof(double);
  }
};

/// One particle as it arrives.
template <int D>
struct Record {
  bool owned = false;
  Vec<D> x, v, normal, x_body, normal_body, v_wall, accel;
  Real rho = 0, p = 0, m = 0, drho = 0;
  Kind kind = Kind::fluid;
  std::int32_t body = fluid_body, inside = 0;
  std::uint32_t id = 0;
  std::uint8_t recent = 0;
  const double* extra = nullptr;  // layout.extra values, in the record's bytes (unaligned: read by memcpy)
};

}  // namespace detail

template <int D>
detail::RecordLayout Simulation<D>::record_layout() const {
  detail::RecordLayout L;
  const std::size_t n = particles_.size();
  scheme_->save(L.arrays);
  std::vector<double> widths;
  for (const auto& [name, a] : L.arrays) {
    L.names.push_back(name);
    widths.push_back(n > 0 && a.size() % n == 0 ? double(a.size() / n) : 0.0);
  }
  ranks_->max(widths);
  for (std::size_t a = 0; a < widths.size(); ++a) {
    L.widths.push_back(static_cast<std::size_t>(widths[a]));
    L.extra += L.widths.back();
    L.values.push_back(&L.arrays.at(L.names[a]));
  }
  L.carried = carries_rates() && accel_.size() == n && drho_.size() == n;
  return L;
}

template <int D>
void Simulation<D>::pack(std::size_t i, bool owned, const detail::RecordLayout& L, std::vector<std::byte>& out) const {
  const auto& P = particles_;
  const std::size_t n = P.size();
  const std::size_t start = out.size();
  out.resize(start + L.bytes<D>());
  Cursor w{out.data() + start};
  w.put(std::uint8_t(owned ? 1 : 0));
  w.put(P.x[i]);
  w.put(P.v[i]);
  w.put(P.normal[i]);
  w.put(P.x_body[i]);
  w.put(P.normal_body[i]);
  w.put(P.v_wall[i]);
  w.put(L.carried ? accel_[i] : Vec<D>::Zero().eval());
  w.put(P.rho[i]);
  w.put(P.p[i]);
  w.put(P.m[i]);
  w.put(L.carried ? drho_[i] : Real(0));
  w.put(P.kind[i]);
  w.put(P.body[i]);
  const std::uint32_t id = P.id[i];
  // The crossing flags go with the particle's own record only (a copy's are its owner's).
  const bool flags = owned && id < inside_body_.size();
  w.put(flags ? inside_body_[id] : std::int32_t(0));
  w.put(id);
  w.put(flags ? inside_recent_[id] : std::uint8_t(0));
  for (std::size_t a = 0; a < L.names.size(); ++a) {
    const std::size_t k = L.widths[a];
    const auto& values = *L.values[a];
    for (std::size_t c = 0; c < k; ++c) w.put(values.size() == n * k ? values[i * k + c] : 0.0);
  }
  if (w.at != out.data() + out.size()) throw std::logic_error("Simulation: a particle record of the wrong size");
}

template <int D>
void Simulation<D>::unpack(const std::vector<std::byte>& bytes, const detail::RecordLayout& L,
                           const std::function<void(const detail::Record<D>&)>& take) const {
  const std::size_t size = L.bytes<D>();
  if (bytes.size() % size != 0) throw std::logic_error("Simulation: a particle record of another size arrived");
  detail::Record<D> q;
  for (std::size_t at = 0; at < bytes.size(); at += size) {
    Reader r{bytes.data() + at};
    q.owned = r.get<std::uint8_t>() != 0;
    q.x = r.get<Vec<D>>();
    q.v = r.get<Vec<D>>();
    q.normal = r.get<Vec<D>>();
    q.x_body = r.get<Vec<D>>();
    q.normal_body = r.get<Vec<D>>();
    q.v_wall = r.get<Vec<D>>();
    q.accel = r.get<Vec<D>>();
    q.rho = r.get<Real>();
    q.p = r.get<Real>();
    q.m = r.get<Real>();
    q.drho = r.get<Real>();
    q.kind = r.get<Kind>();
    q.body = r.get<std::int32_t>();
    q.inside = r.get<std::int32_t>();
    q.id = r.get<std::uint32_t>();
    q.recent = r.get<std::uint8_t>();
    q.extra = reinterpret_cast<const double*>(r.at);
    take(q);
  }
}

namespace {

/// The extra values of a record, read without assuming their alignment.
inline double extra_value(const double* extra, std::size_t k) {
  double v;
  std::memcpy(&v, reinterpret_cast<const std::byte*>(extra) + k * sizeof(double), sizeof(double));
  return v;
}

}  // namespace

template <int D>
void Simulation<D>::exchange(bool first) {
  const int me = ranks_->rank(), size = ranks_->size();
  auto& P = particles_;
  const std::size_t n = P.size();
  // Cut anew at the start and, every cut_interval steps, where the work has drifted apart.
  if (first || step_ - cut_step_ >= cut_interval) rebalance(first);
  const detail::RecordLayout L = record_layout();
  const Real width = halo_width();

  // Each of this rank's own particles to its owner (now, by position), and a copy to every other
  // rank whose region it is near; a particle that leaves stays here as a copy where it is near.
  // At the first exchange every rank holds every particle and keeps its own share without a word.
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(size));
  std::vector<std::size_t> stay, copies;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_halo(i)) continue;
    if (is_slot(i)) {  // kept whole on every rank, never sent
      stay.push_back(i);
      continue;
    }
    const int owner = decomposition_.owner(P.x[i]);
    if (owner == me) stay.push_back(i);
    else if (decomposition_.near(me, P.x[i], width)) copies.push_back(i);
    if (first) {
      // Every rank read the same flags (a restart): each keeps those of its own particles.
      if (owner != me && P.id[i] < inside_body_.size()) {
        inside_body_[P.id[i]] = 0;
        inside_recent_[P.id[i]] = 0;
      }
      continue;
    }
    if (owner != me) {
      pack(i, true, L, to[static_cast<std::size_t>(owner)]);
      if (P.id[i] < inside_body_.size()) {
        inside_body_[P.id[i]] = 0;  // the flags went with the particle
        inside_recent_[P.id[i]] = 0;
      }
    }
    for (int q = 0; q < size; ++q)
      if (q != me && q != owner && decomposition_.near(q, P.x[i], width)) pack(i, false, L, to[static_cast<std::size_t>(q)]);
  }
  const auto from = first ? std::vector<std::vector<std::byte>>(static_cast<std::size_t>(size)) : ranks_->exchange(to);

  // The new set: this rank's own particles (those that stayed, then those that came, by sender),
  // then the copies.
  ParticleSet<D> Q;
  std::vector<Vec<D>> accel;
  std::vector<Real> drho;
  std::vector<std::uint8_t> halo;
  std::vector<std::int32_t> owners;
  std::vector<std::vector<double>> moved(L.names.size());  // the scheme's arrays of the new set
  auto add = [&](const Vec<D>& x, const Vec<D>& v, Real rho, Real p, Real m, Kind kind, std::int32_t body,
                 std::uint32_t id, const Vec<D>& normal, const Vec<D>& x_body, const Vec<D>& normal_body,
                 const Vec<D>& v_wall, const Vec<D>& a, Real r, bool copy) {
    const std::size_t k = Q.add(x, v, rho, m, kind, body, normal);
    Q.p[k] = p;
    Q.id[k] = id;
    Q.x_body[k] = x_body;
    Q.normal_body[k] = normal_body;
    Q.v_wall[k] = v_wall;
    accel.push_back(a);
    drho.push_back(r);
    halo.push_back(copy ? 1 : 0);
    // Every rank cuts space alike, so a copy's owner is where its position lies.
    owners.push_back(copy ? decomposition_.owner(x) : me);
  };
  auto keep = [&](std::size_t i, bool copy) {
    add(P.x[i], P.v[i], P.rho[i], P.p[i], P.m[i], P.kind[i], P.body[i], P.id[i], P.normal[i], P.x_body[i],
        P.normal_body[i], P.v_wall[i], L.carried ? accel_[i] : Vec<D>::Zero().eval(), L.carried ? drho_[i] : Real(0),
        copy);
    for (std::size_t a = 0; a < L.names.size(); ++a) {
      const std::size_t w = L.widths[a];
      const auto& values = *L.values[a];
      for (std::size_t c = 0; c < w; ++c) moved[a].push_back(values.size() == n * w ? values[i * w + c] : 0.0);
    }
  };
  auto arrived = [&](bool owned_pass) {
    for (const auto& bytes : from)
      unpack(bytes, L, [&](const detail::Record<D>& q) {
        if (q.owned != owned_pass) return;
        add(q.x, q.v, q.rho, q.p, q.m, q.kind, q.body, q.id, q.normal, q.x_body, q.normal_body, q.v_wall, q.accel,
            q.drho, !q.owned);
        std::size_t k = 0;
        for (std::size_t a = 0; a < L.names.size(); ++a)
          for (std::size_t c = 0; c < L.widths[a]; ++c) moved[a].push_back(extra_value(q.extra, k++));
        if (q.owned && (q.inside != 0 || q.recent != 0)) {
          if (inside_body_.size() <= q.id) {
            inside_body_.resize(q.id + 1, 0);
            inside_recent_.resize(q.id + 1, 0);
          }
          inside_body_[q.id] = q.inside;
          inside_recent_[q.id] = q.recent;
        }
      });
  };
  for (std::size_t i : stay) keep(i, false);
  arrived(true);
  for (std::size_t i : copies) keep(i, true);
  arrived(false);

  particles_ = std::move(Q);
  halo_ = std::move(halo);
  halo_owner_ = std::move(owners);
  halo_routed_ = false;
  const std::size_t m = particles_.size();
  if (L.carried) {
    accel_ = std::move(accel);
    drho_ = std::move(drho);
  } else {
    accel_.assign(m, Vec<D>::Zero());
    drho_.assign(m, 0);
  }
  p_rho2_.resize(m);
  volume_.resize(m);
  wall_force_.assign(m, Vec<D>::Zero());
  auto arrays = L.arrays;
  for (std::size_t a = 0; a < L.names.size(); ++a)
    if (L.widths[a] > 0) arrays[L.names[a]] = std::move(moved[a]);
  scheme_->restore(arrays, m);
  x_ref_.clear();
}

template <int D>
bool Simulation<D>::halo_holds() const {
  // The list's test (neighbour_list_holds) made over every rank's particles and one whole step
  // ahead: the copies stay right for as long as no particle anywhere has moved half a skin since
  // the halo was made (halo_width), and a step evaluates rates up to its end. Copies are included:
  // the list is built over them too.
  if (!keeps_neighbour_list()) return false;  // alike on every rank: the settings and treatments are
  const auto& P = particles_;
  const std::size_t n = P.size();
  const bool usable = halo_routed_ && x_ref_.size() == n;
  Motion moved;
  if (usable) moved = motion_since_build();
  const auto [d2max, v2max, v2fluid] = moved;
  std::vector<double> m = {usable ? 0.0 : 1.0, double(d2max), double(v2max), double(v2fluid)};
  ranks_->max(m);
  if (m[0] > 0) return false;
  const double half_skin = 0.5 * double(settings_.neighbour_skin * kernel_.support_radius());
  const double dt = settings_.adaptive_dt ? sound_dt(std::sqrt(m[3])) : settings_.dt;
  return std::sqrt(m[1]) + dt * std::sqrt(m[2]) <= half_skin;
}

template <int D>
void Simulation<D>::route_halo() {
  // Each copy's owner is known (halo_owner_); the owner is told, by id, which of its particles
  // this rank holds and in which order, so that a refresh needs no ids and no search.
  const int me = ranks_->rank(), size = ranks_->size();
  const auto& P = particles_;
  const std::size_t n = P.size();
  std::vector<std::vector<std::byte>> ask(static_cast<std::size_t>(size));
  halo_recv_.assign(static_cast<std::size_t>(size), {});
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_halo(i)) continue;
    const int owner = halo_owner_[i];
    if (owner < 0 || owner >= size || owner == me)
      throw std::logic_error("Simulation: halo copy of particle id " + std::to_string(P.id[i]) + " has no owner");
    halo_recv_[static_cast<std::size_t>(owner)].push_back(static_cast<std::uint32_t>(i));
    Writer{ask[static_cast<std::size_t>(owner)]}.put(P.id[i]);
  }
  const auto asked = ranks_->exchange(ask);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> own;  // (id, index), by id
  own.reserve(owned_count());
  for (std::size_t i = 0; i < n; ++i)
    if (!is_halo(i)) own.emplace_back(P.id[i], static_cast<std::uint32_t>(i));
  std::sort(own.begin(), own.end());
  halo_send_.assign(static_cast<std::size_t>(size), {});
  for (int q = 0; q < size; ++q) {
    const auto& bytes = asked[static_cast<std::size_t>(q)];
    auto& send = halo_send_[static_cast<std::size_t>(q)];
    send.reserve(bytes.size() / sizeof(std::uint32_t));
    for (Reader r{bytes.data()}; r.at < bytes.data() + bytes.size();) {
      const auto id = r.get<std::uint32_t>();
      const auto it = std::lower_bound(own.begin(), own.end(), std::make_pair(id, std::uint32_t(0)));
      if (it == own.end() || it->first != id)
        throw std::logic_error("Simulation: rank " + std::to_string(q) + " holds a copy of particle id " +
                               std::to_string(id) + ", which rank " + std::to_string(me) + " does not own");
      send.push_back(it->second);
    }
  }
  halo_routed_ = true;
}

template <int D>
void Simulation<D>::refresh_halo() {
  // The owners' records into the copies' places, along the routes: every copy is overwritten
  // (also those the last step got wrong at the halo's edge), and nothing else changes.
  const int size = ranks_->size();
  auto& P = particles_;
  const std::size_t n = P.size();
  const detail::RecordLayout L = record_layout();
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(size));
  for (int q = 0; q < size; ++q) {
    auto& out = to[static_cast<std::size_t>(q)];
    const auto& send = halo_send_[static_cast<std::size_t>(q)];
    out.reserve(send.size() * L.bytes<D>());
    for (std::uint32_t i : send) pack(i, false, L, out);
  }
  const auto from = ranks_->exchange(to);
  auto arrays = L.arrays;
  std::vector<std::vector<double>*> extra(L.names.size(), nullptr);
  bool any_extra = false;
  for (std::size_t a = 0; a < L.names.size(); ++a) {
    auto& values = arrays[L.names[a]];
    if (L.widths[a] > 0 && values.size() == n * L.widths[a]) {
      extra[a] = &values;
      any_extra = true;
    }
  }
  for (int src = 0; src < size; ++src) {
    const auto& places = halo_recv_[static_cast<std::size_t>(src)];
    std::size_t k = 0;
    unpack(from[static_cast<std::size_t>(src)], L, [&](const detail::Record<D>& q) {
      if (k >= places.size() || P.id[places[k]] != q.id)
        throw std::logic_error("Simulation: rank " + std::to_string(src) + " sent particle id " + std::to_string(q.id) +
                               " off its route");
      const std::size_t i = places[k++];
      P.x[i] = q.x;
      P.v[i] = q.v;
      P.normal[i] = q.normal;
      P.x_body[i] = q.x_body;
      P.normal_body[i] = q.normal_body;
      P.v_wall[i] = q.v_wall;
      P.rho[i] = q.rho;
      P.p[i] = q.p;
      P.m[i] = q.m;
      if (L.carried) {
        accel_[i] = q.accel;
        drho_[i] = q.drho;
      }
      std::size_t c = 0;
      for (std::size_t a = 0; a < L.names.size(); ++a)
        for (std::size_t w = 0; w < L.widths[a]; ++w, ++c)
          if (extra[a]) (*extra[a])[i * L.widths[a] + w] = extra_value(q.extra, c);
    });
    if (k != places.size())
      throw std::logic_error("Simulation: rank " + std::to_string(src) + " sent " + std::to_string(k) + " of " +
                             std::to_string(places.size()) + " copies");
  }
  if (any_extra) scheme_->restore(arrays, n);
}

template <int D>
void Simulation<D>::gather(Simulation<D>* whole) const {
  // Every rank's own particles to rank 0, each into its place (its id) in `whole`, with what a
  // checkpoint keeps of it; then the clock, the bodies and what the drivers keep.
  const int size = ranks_ ? ranks_->size() : 1;
  if (!ranks_) throw std::logic_error("Simulation::gather: not a distributed run");
  const detail::RecordLayout L = record_layout();
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(size));
  to[0].reserve(owned_count() * L.bytes<D>());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (is_own(i)) pack(i, true, L, to[0]);
  const auto from = ranks_->exchange(to);
  if (ranks_->rank() != 0) return;
  if (!whole) throw std::invalid_argument("Simulation::gather: rank 0 needs the simulation to gather into");
  auto& W = whole->particles_;
  const std::size_t N = W.size();
  std::vector<Vec<D>> accel(N, Vec<D>::Zero());
  std::vector<Real> drho(N, 0);
  std::vector<std::int32_t> flags(N, 0);
  auto arrays = L.arrays;
  for (std::size_t a = 0; a < L.names.size(); ++a)
    if (L.widths[a] > 0) arrays[L.names[a]].assign(N * L.widths[a], 0.0);
  std::size_t count = 0;
  for (const auto& bytes : from)
    unpack(bytes, L, [&](const detail::Record<D>& q) {
      if (q.id >= N || W.id[q.id] != q.id)
        throw std::logic_error("Simulation::gather: particle id " + std::to_string(q.id) + " has no place in the whole set");
      const std::size_t i = q.id;
      W.x[i] = q.x;
      W.v[i] = q.v;
      W.rho[i] = q.rho;
      W.p[i] = q.p;
      W.m[i] = q.m;
      W.normal[i] = q.normal;
      W.v_wall[i] = q.v_wall;
      accel[i] = q.accel;
      drho[i] = q.drho;
      flags[i] = 2 * q.inside + q.recent;
      std::size_t k = 0;
      for (std::size_t a = 0; a < L.names.size(); ++a)
        for (std::size_t c = 0; c < L.widths[a]; ++c) arrays[L.names[a]][i * L.widths[a] + c] = extra_value(q.extra, k++);
      ++count;
    });
  if (count != N)
    throw std::logic_error("Simulation::gather: " + std::to_string(count) + " particles came for a whole set of " +
                           std::to_string(N));
  whole->accel_ = std::move(accel);
  whole->drho_ = std::move(drho);
  whole->set_crossing_flags(flags);
  whole->scheme_->restore(arrays, N);
  gather_clock_and_bodies(whole);
  whole->phase_times_ = phase_times_;
  whole->builds_ = builds_;
}

template <int D>
void Simulation<D>::gather_clock_and_bodies(Simulation<D>* whole) const {
  whole->time_ = time_;
  whole->step_ = step_;
  whole->dt_ = dt_;
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    whole->boundaries_[b].pose = boundaries_[b].pose;
    whole->boundaries_[b].initial_pose = boundaries_[b].initial_pose;
    whole->boundaries_[b].load = boundaries_[b].load;
  }
  for (std::size_t k = 0; k < drivers_.size() && k < whole->drivers_.size(); ++k)
    whole->drivers_[k]->restore_state(drivers_[k]->state());
}

template <int D>
void Simulation<D>::gather_state(Simulation<D>* whole) const {
  if (!ranks_) throw std::logic_error("Simulation::gather_state: not a distributed run");
  constexpr std::size_t size = sizeof(std::uint32_t) + 2 * sizeof(Vec<D>) + 2 * sizeof(Real);
  const auto& P = particles_;
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(ranks_->size()));
  auto& out = to[0];
  out.resize(owned_count() * size);
  std::byte* at = out.data();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_own(i)) continue;
    std::memcpy(at, &P.id[i], sizeof(std::uint32_t));
    std::memcpy(at += sizeof(std::uint32_t), &P.x[i], sizeof(Vec<D>));
    std::memcpy(at += sizeof(Vec<D>), &P.v[i], sizeof(Vec<D>));
    std::memcpy(at += sizeof(Vec<D>), &P.rho[i], sizeof(Real));
    std::memcpy(at += sizeof(Real), &P.p[i], sizeof(Real));
    at += sizeof(Real);
  }
  const auto from = ranks_->exchange(to);
  if (ranks_->rank() != 0) return;
  if (!whole) throw std::invalid_argument("Simulation::gather_state: rank 0 needs the simulation to gather into");
  auto& W = whole->particles_;
  const std::size_t N = W.size();
  std::size_t count = 0;
  for (const auto& bytes : from) {
    if (bytes.size() % size != 0) throw std::logic_error("Simulation::gather_state: a record of another size arrived");
    for (const std::byte* r = bytes.data(); r < bytes.data() + bytes.size(); ++count) {
      std::uint32_t i;
      std::memcpy(&i, r, sizeof(std::uint32_t));
      if (i >= N || W.id[i] != i)
        throw std::logic_error("Simulation::gather_state: particle id " + std::to_string(i) + " has no place in the whole set");
      std::memcpy(static_cast<void*>(&W.x[i]), r += sizeof(std::uint32_t), sizeof(Vec<D>));
      std::memcpy(static_cast<void*>(&W.v[i]), r += sizeof(Vec<D>), sizeof(Vec<D>));
      std::memcpy(&W.rho[i], r += sizeof(Vec<D>), sizeof(Real));
      std::memcpy(&W.p[i], r += sizeof(Real), sizeof(Real));
      r += sizeof(Real);
    }
  }
  if (count != N)
    throw std::logic_error("Simulation::gather_state: " + std::to_string(count) + " particles came for a whole set of " +
                           std::to_string(N));
  gather_clock_and_bodies(whole);
}

#define SPH_DISTRIBUTION(D)                                                        \
  template void Simulation<D>::distribute(std::shared_ptr<Collective>);            \
  template std::size_t Simulation<D>::owned_count() const;                         \
  template Real Simulation<D>::halo_width() const;                                 \
  template Real Simulation<D>::rates_width() const;                                \
  template void Simulation<D>::global_maxima(Real&, Real&) const;                  \
  template void Simulation<D>::rebalance(bool);                                    \
  template void Simulation<D>::exchange(bool);                                     \
  template bool Simulation<D>::halo_holds() const;                                 \
  template void Simulation<D>::route_halo();                                       \
  template void Simulation<D>::refresh_halo();                                     \
  template detail::RecordLayout Simulation<D>::record_layout() const;              \
  template void Simulation<D>::pack(std::size_t, bool, const detail::RecordLayout&, std::vector<std::byte>&) const; \
  template void Simulation<D>::unpack(const std::vector<std::byte>&, const detail::RecordLayout&,          \
                                      const std::function<void(const detail::Record<D>&)>&) const;         \
  template void Simulation<D>::gather(Simulation<D>*) const;                        \
  template void Simulation<D>::gather_clock_and_bodies(Simulation<D>*) const;   \
  template void Simulation<D>::gather_state(Simulation<D>*) const;
SPH_DISTRIBUTION(2)
SPH_DISTRIBUTION(3)
#undef SPH_DISTRIBUTION

}  // namespace sph
