// sph.Simulation2D / Simulation3D: the library (libsph) and the Bullet coupling from Python.
// Settings come from the apps' solver keys (apps/framework/solver_keys.hpp: the same names,
// defaults, checks and messages as a case's keys), walls and bodies by treatment name.
#include "module.hpp"

#include "framework/parameters.hpp"
#include "framework/solver_keys.hpp"

#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/io/simulation_checkpoint.hpp>
#include <sph/io/snapshot.hpp>
#include <sph/probes.hpp>
#include <sph/simulation.hpp>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::python {

namespace {

template <int D>
Vec<D> vec(const std::vector<double>& a, const char* what) {
  if (a.size() != std::size_t(D))
    throw py::value_error(std::string(what) + ": expected " + std::to_string(D) + " numbers, got " +
                          std::to_string(a.size()));
  Vec<D> v;
  for (int k = 0; k < D; ++k) v[k] = Real(a[std::size_t(k)]);
  return v;
}

template <int D>
std::vector<double> list(const Vec<D>& v) {
  std::vector<double> a(D);
  for (int k = 0; k < D; ++k) a[std::size_t(k)] = double(v[k]);
  return a;
}

Polygon polygon(const std::vector<std::vector<double>>& points) {
  if (points.size() < 3) throw py::value_error("polygon: expected at least 3 vertices");
  Polygon p;
  for (const auto& q : points) p.push_back(vec<2>(q, "polygon vertex"));
  return p;
}


/// The treatment options: the simulation's keys (as a case has them), then those given.
TreatmentOptions options_over(TreatmentOptions base, const py::dict& given) {
  for (const auto& [k, v] : given) {
    const std::string key = py::str(k);
    const TreatmentOption* option = nullptr;
    for (const auto& o : boundary_treatment_options())
      if (o.key == key) option = &o;
    if (!option) {
      std::string known;
      for (const auto& o : boundary_treatment_options()) known += (known.empty() ? "" : ", ") + o.key;
      throw app::CaseError("unknown treatment option '" + key + "' (the options: " + known + ")");
    }
    if (option->is_word()) base.words[key] = py::str(v);
    else base.numbers[key] = v.cast<double>();
  }
  return base;
}

template <int D>
struct Body {
  std::int32_t index;
  std::string name;
  btRigidBody* rigid = nullptr;  // the Bullet body (owned by the world)
  bool kinematic = false;
};

template <int D>
class PySimulation {
 public:
  /// Started by mpirun over several ranks (interpreter_ranks), the simulation runs over all of
  /// them: every rank builds the whole case alike, initialize() splits it among them, and the
  /// calls that read or write the whole state are collective (docs/python.md). `whole` builds
  /// the copy rank 0 gathers that state into, on one process.
  PySimulation(const std::vector<std::string>& sets, const std::optional<std::vector<double>>& lo,
               const std::optional<std::vector<double>>& hi, bool whole = false)
      : sets_(sets), lo_(lo), hi_(hi) {
    if (!whole) ranks_ = interpreter_ranks();
    app::SolverDefaults defaults;
    app::declare_solver_keys(keys_, D, defaults);
    for (const auto& s : sets) keys_.set_override(s);
    settings_ = app::settings_from<D>(keys_);
    if (lo) settings_.domain_lo = vec<D>(*lo, "domain_lo");
    if (hi) settings_.domain_hi = vec<D>(*hi, "domain_hi");
    sim_ = std::make_unique<Simulation<D>>(settings_);
  }

  Simulation<D>& sim() { return *sim_; }
  const Settings<D>& settings() const { return settings_; }
  const app::ParameterSet& keys() const { return keys_; }

  std::unique_ptr<BoundaryTreatment<D>> treatment(const std::optional<std::string>& name, const py::dict& options,
                                                   const TreatmentOptions& base) {
    const std::string n = name ? *name : keys_.string("boundary");
    try {
      return make_boundary_treatment<D>(n, options_over(base, options));
    } catch (const std::invalid_argument& e) {
      throw app::CaseError(e.what());
    }
  }

  std::int32_t add_wall(const std::string& name, const SolidGeometry<D>& solid, const std::optional<std::string>& t,
                        const py::dict& options) {
    not_started("add_wall");
    auto tr = treatment(t, options, app::treatment_options(keys_));
    const auto i = sim_->add_boundary(name, std::move(tr), solid);
    solids_.push_back(solid);
    record([=](PySimulation& w) { w.add_wall(name, solid, t, options); });
    return i;
  }

  coupling::CoupledBodies<D>& coupled() {
    if (!bodies_) {
      world_ = std::make_shared<coupling::RigidWorld>(settings_.gravity);
      bodies_ = std::make_shared<coupling::CoupledBodies<D>>(world_);
    }
    return *bodies_;
  }

  void add_static_box(const std::vector<double>& lo, const std::vector<double>& hi) {
    record([=](PySimulation& w) { w.add_static_box(lo, hi); });
    coupled();
    std::array<double, 3> l{0, 0, 0}, h{0, 0, 0};
    const auto a = vec<D>(lo, "lo"), b = vec<D>(hi, "hi");
    for (int k = 0; k < D; ++k) l[std::size_t(k)] = a[k], h[std::size_t(k)] = b[k];
    world_->add_static_box(l, h);
  }

  /// A rigid body of the given shape, coupled with Bullet; with `pose` (a Python function of t)
  /// kinematic.
  Body<D> add_rigid_body(const std::string& name, const std::string& shape, const std::optional<std::vector<double>>& size,
                         std::optional<double> radius, const std::optional<std::vector<std::vector<double>>>& vertices,
                         std::optional<double> mass, std::optional<double> density,
                         const std::optional<std::vector<double>>& inertia, const std::optional<std::vector<double>>& centre,
                         const std::optional<std::vector<double>>& rotation, const std::optional<std::vector<double>>& velocity,
                         const std::optional<std::vector<double>>& omega, const std::optional<std::string>& treatment_name,
                         const std::optional<py::dict>& options, std::optional<py::function> pose) {
    not_started("add_rigid_body");
    record([=](PySimulation& w) {
      w.add_rigid_body(name, shape, size, radius, vertices, mass, density, inertia, centre, rotation, velocity, omega,
                       treatment_name, options, pose);
    });
    const bool kinematic = bool(pose);
    // Geometry: the Bullet shape about the centre of mass, the solid in the lab frame, the area
    // (2D, per metre of depth) or volume, and the polar moment (2D polygons).
    std::unique_ptr<btCollisionShape> bt;
    double measure = 0;
    std::optional<double> polar;
    Vec<D> c = Vec<D>::Zero();
    RigidPose<D> start;
    std::function<SolidGeometry<D>(const RigidPose<D>&)> solid_at;
    std::function<double(double)> mass_of;  // from the density, as the C++ examples compute it
    double angle = 0;
    const double pi = std::acos(-1.0);
    if constexpr (D == 2) {
      if (rotation) {
        if (rotation->size() != 1) throw py::value_error("angle: expected one number (radians) in 2D");
        angle = (*rotation)[0];
      }
      start.rotation = rotation_2d(Real(angle));
      if (shape == "box") {
        if (!size) throw py::value_error("shape 'box': give size = (width, height)");
        const Vec<2> s = vec<2>(*size, "size");
        bt = std::make_unique<btBoxShape>(btVector3(s.x() / 2, s.y() / 2, 0.5));
        measure = double(s.x() * s.y());
        mass_of = [s](double rho) { return rho * double(s.x()) * double(s.y()); };
        solid_at = [s](const RigidPose<2>& q) {
          Polygon outline;
          for (const auto& k : {Vec<2>(-1, -1), Vec<2>(1, -1), Vec<2>(1, 1), Vec<2>(-1, 1)})
            outline.push_back(q.centre + q.rotation * Vec<2>(k.x() * s.x() / 2, k.y() * s.y() / 2));
          return polygon_solid(outline);
        };
      } else if (shape == "circle") {
        if (!radius) throw py::value_error("shape 'circle': give radius");
        const double r = *radius;
        bt = coupling::circle_shape(r);
        measure = pi * r * r;
        mass_of = [r, pi](double rho) { return rho * pi * r * r; };
        const Real spacing = settings_.dx;
        solid_at = [r, spacing](const RigidPose<2>& q) { return circle_solid(q.centre, Real(r), spacing); };
      } else if (shape == "polygon") {
        if (!vertices) throw py::value_error("shape 'polygon': give vertices (a convex polygon, in the lab frame)");
        Polygon p = polygon(*vertices);
        const auto pm = coupling::polygon_mass(p);
        Polygon about;
        for (const auto& v : p) about.push_back(v - pm.centroid);
        bt = coupling::polygon_shape(about);
        measure = pm.area;
        polar = pm.polar_moment;
        if (!centre) c = pm.centroid;
        // The polygon as given is the body at angle 0 about its centroid.
        solid_at = [about](const RigidPose<2>& q) {
          Polygon outline;
          for (const auto& v : about) outline.push_back(q.to_lab(v));
          return polygon_solid(outline);
        };
      } else {
        throw py::value_error("shape '" + shape + "': the 2D shapes are box, circle and polygon");
      }
    } else {
      if (rotation) {
        if (rotation->size() != 4) throw py::value_error("rotation: expected a unit quaternion (w, x, y, z) in 3D");
        const Eigen::Quaternion<Real> q{Real((*rotation)[0]), Real((*rotation)[1]), Real((*rotation)[2]), Real((*rotation)[3])};
        start.rotation = q.normalized().toRotationMatrix();
      }
      if (shape == "box") {
        if (!size) throw py::value_error("shape 'box': give size = (lx, ly, lz)");
        const Vec<3> s = vec<3>(*size, "size");
        const Vec<3> half = s / 2;
        bt = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
        measure = double(s.x() * s.y() * s.z());
        mass_of = [s](double rho) { return rho * double(s.x()) * double(s.y()) * double(s.z()); };
        solid_at = [half](const RigidPose<3>& q) { return coupling::box_solid(q, half); };
      } else if (shape == "sphere") {
        if (!radius) throw py::value_error("shape 'sphere': give radius");
        const double r = *radius;
        bt = std::make_unique<btSphereShape>(r);
        measure = 4.0 / 3.0 * pi * r * r * r;
        mass_of = [r, pi](double rho) { return rho * 4.0 / 3.0 * pi * r * r * r; };
        solid_at = [r](const RigidPose<3>& q) { return coupling::sphere_solid(q.centre, Real(r)); };
      } else {
        throw py::value_error("shape '" + shape + "': the 3D shapes are box and sphere");
      }
    }
    if (centre) c = vec<D>(*centre, "centre");
    start.centre = c;
    double m = 0;
    if (!kinematic) {
      if (mass && density) throw py::value_error("give mass or density, not both");
      if (mass) m = *mass;
      else if (density) m = mass_of ? mass_of(*density) : *density * measure;
      else throw py::value_error("a dynamic body needs mass or density (a kinematic one: pose)");
      if (!(m > 0)) throw py::value_error("mass must be > 0");
    } else if (mass || density) {
      throw py::value_error("a kinematic body (pose given) has no mass or density: it follows pose(t)");
    }
    std::optional<std::array<double, 3>> moments;
    if (inertia) {
      if constexpr (D == 2) {
        if (inertia->size() != 1) throw py::value_error("inertia: expected one number in 2D (about z, per metre of depth)");
        moments = std::array<double, 3>{1, 1, (*inertia)[0]};
      } else {
        if (inertia->size() != 3) throw py::value_error("inertia: expected the 3 principal moments in 3D");
        moments = std::array<double, 3>{(*inertia)[0], (*inertia)[1], (*inertia)[2]};
      }
    } else if (polar && !kinematic) {
      moments = std::array<double, 3>{1, 1, m / measure * *polar};
    }

    coupled();
    btTransform t;
    t.setIdentity();
    if constexpr (D == 2) {
      t.setOrigin(btVector3(c.x(), c.y(), 0));
      t.setRotation(btQuaternion(btVector3(0, 0, 1), angle));
    } else {
      t.setOrigin(btVector3(c.x(), c.y(), c.z()));
      const Eigen::Quaternion<Real> q(start.rotation);
      t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    }
    btRigidBody& rb = world_->create_body(std::move(bt), m, t, moments);
    if (velocity) {
      const Vec<D> v = vec<D>(*velocity, "velocity");
      rb.setLinearVelocity(D == 2 ? btVector3(v[0], v[1], 0) : btVector3(v[0], v[1], v[D - 1]));
    }
    if (omega) {
      if constexpr (D == 2) {
        if (omega->size() != 1) throw py::value_error("omega: expected one number in 2D");
        rb.setAngularVelocity(btVector3(0, 0, (*omega)[0]));
      } else {
        const Vec<3> w = vec<3>(*omega, "omega");
        rb.setAngularVelocity(btVector3(w.x(), w.y(), w.z()));
      }
    }
    const TreatmentOptions base = coupling::body_treatment_options();
    auto tr = treatment(treatment_name ? treatment_name : std::optional<std::string>("coupled_dynamic"),
                        options ? *options : py::dict(), base);
    typename coupling::CoupledBodies<D>::Motion motion;
    if (kinematic) motion = python_motion(*pose);
    const auto solid = solid_at(start);
    std::int32_t index;
    try {
      index = bodies_->attach(*sim_, rb, name, std::move(tr), solid, motion);
    } catch (const std::invalid_argument& e) {
      throw app::CaseError(e.what());
    } catch (const std::exception&) {
      error_->rethrow();  // a Python error in pose(t)
      throw;
    }
    solids_.push_back(solid);
    Body<D> b{index, name, &rb, kinematic};
    return b;
  }

  /// A Motion from a Python function pose(t) -> centre, rotation[, velocity, omega] (2D: angle
  /// and omega numbers); without velocities they are central differences of the pose.
  typename coupling::CoupledBodies<D>::Motion python_motion(py::function f) {
    // Held in a shared_ptr whose deleter takes the GIL: the std::function may be destroyed
    // anywhere.
    auto fn = std::shared_ptr<py::function>(new py::function(std::move(f)), [](py::function* p) {
      py::gil_scoped_acquire gil;
      delete p;
    });
    auto error = error_;
    return [fn, error](double t) -> RigidPose<D> {
      py::gil_scoped_acquire gil;
      auto pose_at = [&](double s, bool& has_rates) {
        RigidPose<D> q;
        py::tuple r = py::tuple((*fn)(s));
        if (r.size() != 2 && r.size() != 4)
          throw std::runtime_error("pose(t) must return (centre, angle) or (centre, angle, velocity, omega)");
        q.centre = vec<D>(r[0].cast<std::vector<double>>(), "pose(t) centre");
        if constexpr (D == 2) {
          q.rotation = rotation_2d(Real(r[1].cast<double>()));
        } else {
          const auto w = r[1].cast<std::vector<double>>();
          if (w.size() != 4) throw std::runtime_error("pose(t): the rotation in 3D is a quaternion (w, x, y, z)");
          q.rotation = Eigen::Quaternion<Real>{Real(w[0]), Real(w[1]), Real(w[2]), Real(w[3])}.normalized().toRotationMatrix();
        }
        has_rates = r.size() == 4;
        if (has_rates) {
          q.velocity = vec<D>(r[2].cast<std::vector<double>>(), "pose(t) velocity");
          if constexpr (D == 2) q.omega[0] = Real(r[3].cast<double>());
          else q.omega = vec<3>(r[3].cast<std::vector<double>>(), "pose(t) omega");
        }
        return q;
      };
      try {
        bool rates = false;
        RigidPose<D> q = pose_at(t, rates);
        if (!rates) {
          const double e = 1e-6;
          bool dummy = false;
          const RigidPose<D> a = pose_at(t - e, dummy), b = pose_at(t + e, dummy);
          q.velocity = (b.centre - a.centre) / Real(2 * e);
          const Mat<D> dR = (b.rotation - a.rotation) / Real(2 * e);
          const Mat<D> W = dR * q.rotation.transpose();  // skew(omega)
          if constexpr (D == 2) q.omega[0] = W(1, 0);
          else q.omega = Vec<3>(W(2, 1), W(0, 2), W(1, 0));
        }
        return q;
      } catch (py::error_already_set& e) {
        error->keep(e);
        throw std::runtime_error("pose(t) raised");
      } catch (const py::cast_error& e) {
        throw std::runtime_error(std::string("pose(t): ") + e.what());
      }
    };
  }

  std::size_t fill_box(const std::vector<double>& lo, const std::vector<double>& hi) {
    not_started("fill_box");
    record([=](PySimulation& w) { w.fill_box(lo, hi); });
    return sph::fill_box<D>(sim_->particles(), settings_, vec<D>(lo, "lo"), vec<D>(hi, "hi"), solid_pointers());
  }

  std::size_t fill_polygon(const std::vector<std::vector<double>>& region) {
    not_started("fill_polygon");
    record([=](PySimulation& w) { w.fill_polygon(region); });
    if constexpr (D == 2) return sph::fill_polygon(sim_->particles(), settings_, polygon(region), solid_pointers());
    else throw py::value_error("fill_polygon is 2D only");
  }

  void set_hydrostatic(double surface) {
    record([=](PySimulation& w) { w.set_hydrostatic(surface); });
    sph::set_hydrostatic<D>(sim_->particles(), settings_, Real(surface));
  }

  /// Collective over the ranks: splits the case among them (Simulation::distribute) and
  /// prepares the first step.
  void initialize() {
    if (started_) throw py::value_error("initialize: the simulation is already initialized");
    split_among_ranks();
    sim_->initialize();
    started_ = true;
  }

  /// This interpreter's rank and the job's size ((0, 1) on one process).
  bool root() const { return !ranks_ || ranks_->rank() == 0; }

  /// Steps until time t (or n steps), the GIL released; Ctrl-C and a Python error in pose(t) or
  /// progress stop at the next step.
  long long advance(double until, long long max_steps, std::optional<py::function> progress, double every) {
    if (!started_) initialize();
    long long done = 0;
    error_->reset();
    double last = wall();
    {
      py::gil_scoped_release release;
      // Over several ranks every decision to stop, or to call progress, is taken by all ranks
      // together after each step (one reduction): a rank that left the loop alone would leave the
      // others waiting in the next step's exchange.
      bool stop = false;
      while ((max_steps < 0 || done < max_steps) && sim_->time() < until - 1e-12) {
        try {
          sim_->step();
          ++done;
        } catch (const std::exception&) {
          if (!error_->has_error()) throw;
          stop = true;
        }
        if (sim_->failure()) break;  // decided over the ranks (Simulation::step)
        stop = stop || error_->interrupted();
        bool due = progress && wall() - last >= every;
        if (ranks_) {
          std::vector<double> flags = {stop ? 1.0 : 0.0, due && root() ? 1.0 : 0.0};
          ranks_->max(flags);  // rank 0's clock decides when progress is called
          stop = flags[0] > 0;
          due = progress && flags[1] > 0;
        }
        if (stop) break;
        if (due) {
          last = wall();
          py::gil_scoped_acquire gil;
          try {
            (*progress)(sim_->time(), sim_->step_count());
          } catch (py::error_already_set& e) {
            error_->keep(e);
            stop = true;
            if (!ranks_) break;  // over ranks: at the next step's reduction, with the others
          }
        }
      }
    }
    error_->rethrow();
    if (sim_->failure()) throw SimulationFailure(*sim_->failure());
    return done;
  }

  py::dict body_state(const Body<D>& b) const {
    const auto& boundary = sim_->boundaries().at(std::size_t(b.index));
    // A dynamic body: the Bullet body's centre-of-mass transform and velocities (what
    // coupling::pose_of reads); a kinematic one: the pose its function gave (Bullet's velocity of
    // a kinematic body is the mean over the step).
    const RigidPose<D> q = b.rigid && !b.kinematic ? coupling::pose_of<D>(*b.rigid) : boundary.pose;
    const auto& load = boundary.load;
    py::dict d;
    d["centre"] = list<D>(q.centre);
    d["velocity"] = list<D>(q.velocity);
    d["force"] = list<D>(load.force);
    if constexpr (D == 2) {
      d["angle"] = std::atan2(double(q.rotation(1, 0)), double(q.rotation(0, 0)));
      d["omega"] = double(q.omega[0]);
      d["torque"] = double(load.torque[0]);
    } else {
      const Eigen::Quaternion<Real> r(q.rotation);
      d["rotation"] = std::vector<double>{r.w(), r.x(), r.y(), r.z()};
      d["omega"] = list<3>(q.omega);
      d["torque"] = list<3>(load.torque);
    }
    return d;
  }

  /// Collective over the ranks (the whole state gathered on rank 0, which probes it and sends
  /// the values to every rank): the same values on every rank, as on one process.
  std::vector<double> probe(const std::vector<std::vector<double>>& points) {
    std::vector<Vec<D>> p;
    for (const auto& q : points) p.push_back(vec<D>(q, "probe point"));
    if (started_ && ranks_) sim_->gather_state(whole_sim());
    std::vector<double> out;
    if (root()) {
      const Simulation<D>& from = started_ && ranks_ ? *whole_sim() : *sim_;
      const auto v = probe_pressures<D>(from.particles(), from.kernel(), p, from.split());
      out.assign(v.begin(), v.end());
    }
    if (started_ && ranks_) {
      // As text: the values' bits, from rank 0 to every rank.
      std::string bytes(out.size() * sizeof(double), '\0');
      if (root()) std::memcpy(bytes.data(), out.data(), bytes.size());
      bytes = ranks_->broadcast(bytes, 0);
      out.resize(bytes.size() / sizeof(double));
      std::memcpy(out.data(), bytes.data(), bytes.size());
    }
    return out;
  }

  /// Collective over the ranks: rank 0 writes the whole state, gathered.
  void write_snapshot(const std::string& file) {
    if (started_ && ranks_) sim_->gather(whole_sim());
    if (!root()) return;
    const Simulation<D>& from = started_ && ranks_ ? *whole_sim() : *sim_;
    io::write_snapshot<D>(file, from.particles(), from.time(), from.step_count());
  }
  void write_checkpoint(const std::string& file) {
    if (!started_) throw py::value_error("write_checkpoint: initialize (or step) first");
    if (ranks_) sim_->gather(whole_sim());
    if (root()) io::write_simulation_checkpoint<D>(file, ranks_ ? *whole_sim() : *sim_);
    if (ranks_) ranks_->broadcast(std::string(), 0);  // no rank reads the file before it is written
  }
  /// Reads a checkpoint into this simulation, built as for the run that wrote it (on any number
  /// of ranks: it holds the whole run), and initializes it from there. Collective.
  void read_checkpoint(const std::string& file) {
    not_started("read_checkpoint");
    split_among_ranks();  // each rank then keeps its own region of what it reads
    io::read_simulation_checkpoint<D>(file, *sim_);
    sim_->initialize(true);
    started_ = true;
  }

  /// Whether particle i is this rank's own (not a copy of another rank's): every particle on
  /// one process.
  bool is_own(std::size_t i) const { return sim_->is_own(i); }
  std::size_t own_count() const { return sim_->owned_count(); }

  bool started() const { return started_; }

  /// Raised for a simulation that stopped (a non-finite value, a particle out of the domain).
  struct SimulationFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

 private:
  static double wall() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  void not_started(const char* what) const {
    if (started_)
      throw py::value_error(std::string(what) + ": the simulation has started; walls, bodies and fluid are added before the first step");
  }
  std::vector<const SolidGeometry<D>*> solid_pointers() const {
    std::vector<const SolidGeometry<D>*> out;
    for (const auto& s : solids_)
      if (s.signed_distance) out.push_back(&s);
    return out;
  }

  /// Keeps a building call for rank 0's copy of the whole case (over several ranks only).
  void record(std::function<void(PySimulation&)> call) {
    if (ranks_ && ranks_->rank() == 0) setup_.push_back(std::move(call));
  }
  /// Over several ranks: rank 0 builds the whole case again, as the calls made it, to gather
  /// the run into (the apps' runner does the same from the case's keys); then every rank keeps
  /// its own region.
  void split_among_ranks() {
    if (!ranks_) return;
    if (ranks_->rank() == 0) {
      whole_ = std::make_unique<PySimulation>(sets_, lo_, hi_, true);
      for (const auto& call : setup_) call(*whole_);
    }
    try {
      sim_->distribute(ranks_);
    } catch (const std::invalid_argument& e) {
      throw app::CaseError(std::string(e.what()) + " (" + std::to_string(ranks_->size()) + " ranks here)");
    }
  }
  Simulation<D>* whole_sim() const { return whole_ ? &whole_->sim() : nullptr; }

  std::vector<std::string> sets_;
  std::optional<std::vector<double>> lo_, hi_;
  std::shared_ptr<Collective> ranks_;
  std::vector<std::function<void(PySimulation&)>> setup_;
  std::unique_ptr<PySimulation> whole_;  // rank 0 of several: the whole run, gathered
  app::ParameterSet keys_;
  Settings<D> settings_;
  std::unique_ptr<Simulation<D>> sim_;
  std::shared_ptr<coupling::RigidWorld> world_;
  std::shared_ptr<coupling::CoupledBodies<D>> bodies_;
  std::vector<SolidGeometry<D>> solids_;
  std::shared_ptr<SignalPoll> error_ = std::make_shared<SignalPoll>();
  bool started_ = false;
};

/// A zero-copy NumPy view of one particle field; `self` (the Python simulation) is its base, so
/// the simulation lives as long as the view.
template <class T>
py::array view(const std::vector<T>& field, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               py::handle self, py::dtype dtype) {
  return py::array(dtype, shape, strides, field.data(), self);
}

template <int D>
void bind_dimension(py::module_& m, const char* name, const char* solid_name, const char* body_name) {
  using S = PySimulation<D>;
  py::class_<SolidGeometry<D>>(m, solid_name, "A solid (wall or body shape): signed distance and bounding box")
      .def_property_readonly("lo", [](const SolidGeometry<D>& s) { return list<D>(s.lo); })
      .def_property_readonly("hi", [](const SolidGeometry<D>& s) { return list<D>(s.hi); })
      .def("signed_distance", [](const SolidGeometry<D>& s, const std::vector<double>& x) {
        return double(s.signed_distance(vec<D>(x, "point")));
      });
  py::class_<Body<D>>(m, body_name)
      .def_readonly("index", &Body<D>::index)
      .def_readonly("name", &Body<D>::name)
      .def_readonly("kinematic", &Body<D>::kinematic);

  py::class_<S>(m, name)
      .def(py::init<const std::vector<std::string>&, const std::optional<std::vector<double>>&,
                    const std::optional<std::vector<double>>&>(),
           py::arg("sets"), py::arg("domain_lo") = py::none(), py::arg("domain_hi") = py::none())
      .def_property_readonly_static("dimension", [](py::object) { return D; })
      .def_property_readonly("dx", [](const S& s) { return double(s.settings().dx); })
      .def_property_readonly("h", [](const S& s) { return double(s.settings().h()); })
      .def_property_readonly("rho0", [](const S& s) { return double(s.settings().eos.rho0); })
      .def_property_readonly("c0", [](const S& s) { return double(s.settings().eos.c0); })
      .def_property_readonly("gravity", [](const S& s) { return list<D>(s.settings().gravity); })
      .def_property_readonly("domain_lo", [](const S& s) { return list<D>(s.settings().domain_lo); })
      .def_property_readonly("domain_hi", [](const S& s) { return list<D>(s.settings().domain_hi); })
      .def("key", [](const S& s, const std::string& key) -> py::object {
        for (const auto& spec : s.keys().specs()) {
          if (spec.key != key) continue;
          switch (spec.type) {
            case app::ParamType::real: return py::cast(s.keys().real(key));
            case app::ParamType::integer: return py::cast(s.keys().integer(key));
            case app::ParamType::boolean: return py::cast(s.keys().boolean(key));
            case app::ParamType::string:
            case app::ParamType::choice: return py::cast(s.keys().string(key));
            case app::ParamType::vector: return py::cast(s.keys().vector(key));
            default: return py::none();
          }
        }
        throw app::CaseError("unknown key '" + key + "'");
      })
      .def("add_wall", &S::add_wall, py::arg("name"), py::arg("solid"), py::arg("treatment") = py::none(),
           py::arg("options") = py::dict())
      .def("add_static_box", &S::add_static_box, py::arg("lo"), py::arg("hi"))
      .def("add_rigid_body", &S::add_rigid_body, py::arg("name"), py::arg("shape"), py::arg("size") = py::none(),
           py::arg("radius") = py::none(), py::arg("vertices") = py::none(), py::arg("mass") = py::none(),
           py::arg("density") = py::none(), py::arg("inertia") = py::none(), py::arg("centre") = py::none(),
           py::arg("rotation") = py::none(), py::arg("velocity") = py::none(), py::arg("omega") = py::none(),
           py::arg("treatment") = py::none(), py::arg("options") = py::none(), py::arg("pose") = py::none())
      .def("fill_box", &S::fill_box, py::arg("lo"), py::arg("hi"))
      .def("fill_polygon", &S::fill_polygon, py::arg("region"))
      .def("set_hydrostatic", &S::set_hydrostatic, py::arg("surface"))
      .def("initialize", &S::initialize)
      .def_property_readonly("started", &S::started)
      .def("advance", &S::advance, py::arg("until"), py::arg("max_steps"), py::arg("progress") = py::none(),
           py::arg("every") = 1.0)
      .def("body_state", &S::body_state, py::arg("body"))
      .def("probe", &S::probe, py::arg("points"))
      .def_property_readonly("root", &S::root)
      .def_property_readonly("own_count", &S::own_count)
      .def("write_snapshot", &S::write_snapshot, py::arg("file"))
      .def("write_checkpoint", &S::write_checkpoint, py::arg("file"))
      .def("read_checkpoint", &S::read_checkpoint, py::arg("file"))
      .def_property_readonly("time", [](S& s) { return s.sim().time(); })
      .def_property_readonly("step_count", [](S& s) { return s.sim().step_count(); })
      .def_property_readonly(
          "phase_times",
          [](S& s) {
            // Wall seconds in each phase of the steps (sph::Phase) since initialize or the last
            // reset: what the apps write to summary.toml's [phases].
            py::dict d;
            const auto& t = s.sim().phase_times();
            for (std::size_t k = 0; k < t.seconds.size(); ++k) d[py::str(std::string(phase_names[k]))] = t.seconds[k];
            return d;
          })
      .def("reset_phase_times", [](S& s) { s.sim().reset_phase_times(); })
      .def_property_readonly("last_dt", [](S& s) { return s.sim().last_dt(); })
      .def_property_readonly("failure", [](S& s) -> py::object {
        if (s.sim().failure()) return py::str(*s.sim().failure());
        return py::none();
      })
      .def_property_readonly("size", [](S& s) { return s.sim().particles().size(); })
      .def_property_readonly("fluid_count", [](S& s) { return s.sim().particles().count(Kind::fluid); })
      .def("fluid_inside_walls", [](S& s) { return s.sim().fluid_inside_walls(); })
      .def_property_readonly("ever_entered", [](S& s) { return s.sim().ever_entered(); })
      .def_property_readonly("boundary_names", [](S& s) {
        std::vector<std::string> n;
        for (const auto& b : s.sim().boundaries()) n.push_back(b.name);
        return n;
      })
      .def("_view", [](py::object self, const std::string& field) -> py::array {
        S& s = self.cast<S&>();
        const auto& P = s.sim().particles();
        const auto n = py::ssize_t(P.size());
        const auto r = py::ssize_t(sizeof(Real));
        const py::dtype real = py::dtype::of<Real>();
        static_assert(sizeof(Vec<D>) == D * sizeof(Real), "Vec<D> must be packed for the NumPy views");
        auto vecs = [&](const std::vector<Vec<D>>& f) {
          return view(f, {n, D}, {py::ssize_t(sizeof(Vec<D>)), r}, self, real);
        };
        if (field == "x") return vecs(P.x);
        if (field == "v") return vecs(P.v);
        if (field == "normal") return vecs(P.normal);
        if (field == "rho") return view(P.rho, {n}, {r}, self, real);
        if (field == "p") return view(P.p, {n}, {r}, self, real);
        if (field == "m") return view(P.m, {n}, {r}, self, real);
        if (field == "kind") return view(P.kind, {n}, {1}, self, py::dtype::of<std::uint8_t>());
        if (field == "body") return view(P.body, {n}, {4}, self, py::dtype::of<std::int32_t>());
        if (field == "id") return view(P.id, {n}, {4}, self, py::dtype::of<std::uint32_t>());
        if (field == "own") {
          // A copy, not a view: whether each particle is this rank's own (all of them on one process).
          py::array_t<bool> own(n);
          auto o = own.mutable_unchecked<1>();
          for (py::ssize_t i = 0; i < n; ++i) o(i) = s.is_own(std::size_t(i));
          return std::move(own);
        }
        throw py::value_error("no particle field '" + field + "' (x, v, rho, p, m, kind, body, id, normal, own)");
      });
}

}  // namespace

void bind_simulation(py::module_& m) {
  static py::exception<std::runtime_error> failure(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const PySimulation<2>::SimulationFailure& e) {
      failure(e.what());
    } catch (const PySimulation<3>::SimulationFailure& e) {
      failure(e.what());
    }
  });
  bind_dimension<2>(m, "Simulation2D", "Solid2D", "Body2D");
  bind_dimension<3>(m, "Simulation3D", "Solid3D", "Body3D");

  m.def("box_tank_2d", [](const std::vector<double>& lo, const std::vector<double>& hi, double t) {
    return box_tank<2>(vec<2>(lo, "lo"), vec<2>(hi, "hi"), Real(t));
  });
  m.def("box_tank_3d", [](const std::vector<double>& lo, const std::vector<double>& hi, double t) {
    return box_tank<3>(vec<3>(lo, "lo"), vec<3>(hi, "hi"), Real(t));
  });
  m.def("polygon_tank", [](const std::vector<std::vector<double>>& p, double t) { return polygon_tank(polygon(p), Real(t)); });
  m.def("polygon_solid", [](const std::vector<std::vector<double>>& p) { return polygon_solid(polygon(p)); });
  m.def("circle_solid", [](const std::vector<double>& c, double r, double spacing) {
    return circle_solid(vec<2>(c, "centre"), Real(r), Real(spacing));
  });
  m.def("box_solid_2d", [](const std::vector<double>& lo, const std::vector<double>& hi) {
    const Vec<2> a = vec<2>(lo, "lo"), b = vec<2>(hi, "hi");
    return polygon_solid(Polygon{a, Vec<2>(b.x(), a.y()), b, Vec<2>(a.x(), b.y())});
  });
  m.def("box_solid_3d", [](const std::vector<double>& lo, const std::vector<double>& hi) {
    const Vec<3> a = vec<3>(lo, "lo"), b = vec<3>(hi, "hi");
    RigidPose<3> q;
    q.centre = (a + b) / 2;
    return coupling::box_solid(q, (b - a) / 2);
  });
  m.def("sphere_solid", [](const std::vector<double>& c, double r) { return coupling::sphere_solid(vec<3>(c, "centre"), Real(r)); });
  m.def("treatment_names", [](int dimension) { return boundary_treatment_names(dimension); }, py::arg("dimension") = 0);
  m.def("treatment_options", [] {
    py::list out;
    for (const auto& o : boundary_treatment_options()) {
      py::dict d;
      d["key"] = o.key;
      d["treatments"] = o.treatments;
      d["description"] = o.description;
      d["unit"] = o.unit;
      if (o.is_word()) {
        d["choices"] = o.choices;
        d["default"] = o.default_word;
      } else {
        d["default"] = o.default_number;
        d["min"] = o.min;
        d["max"] = o.max;
      }
      out.append(d);
    }
    return out;
  });
  m.def("body_treatment_options", [] {
    const auto o = coupling::body_treatment_options();
    py::dict d;
    for (const auto& [k, v] : o.words) d[py::str(k)] = v;
    for (const auto& [k, v] : o.numbers) d[py::str(k)] = v;
    return d;
  });
  m.def("solver_keys", [](int dimension) {
    app::ParameterSet p;
    app::declare_solver_keys(p, dimension, app::SolverDefaults{});
    return p.help();
  }, py::arg("dimension") = 2);
  m.def("set_threads", [](int n) {
    if (n < 1) throw py::value_error("set_threads: n must be >= 1");
    omp_set_num_threads(n);
  });
  m.def("threads", [] { return omp_get_max_threads(); });
}

}  // namespace sph::python
