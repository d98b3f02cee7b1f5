"""sph: weakly compressible SPH with solid boundary treatments and Bullet rigid bodies.

Two ways in (docs/python.md):

* ``sph.run(case, out=..., **keys)`` runs a shipped case (the apps' ``water_entry``,
  ``dam_break``, ...) through the apps' own case runner: the same keys, defaults, checks and
  output files as ``./build/apps/<case> --set key=value``, and a :class:`Result` with the time
  series as NumPy arrays.
* ``sph.Simulation2D`` / ``sph.Simulation3D`` build a simulation of your own: walls and bodies by
  treatment name, fluid boxes, Bullet rigid bodies (dynamic, or kinematic following ``pose(t)``),
  ``step()`` / ``run_until(t)`` and the particle fields as NumPy arrays.
"""

from __future__ import annotations

import math
import numbers
import os
import pathlib
import warnings
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence

import numpy as np

# Installed (PREFIX/lib/python3.X/site-packages/sph), the cases' figure scripts and reference data
# are in PREFIX/share/sph, which the runner looks for beside the program (here the interpreter):
# name it. In a build tree they are read from the source tree.
_up = pathlib.Path(__file__).resolve().parents
if len(_up) > 4 and "SPH_SHARE_DIR" not in os.environ and (_up[4] / "share/sph/scripts/sph_data.py").is_file():
    os.environ["SPH_SHARE_DIR"] = str(_up[4] / "share" / "sph")

from . import _core  # noqa: E402

__all__ = [
    "CaseError", "SimulationError", "run", "Result", "Series", "cases", "case_keys", "case_help",
    "case_values", "Simulation2D", "Simulation3D", "Body", "box_tank", "polygon_tank", "polygon_solid",
    "circle_solid", "box_solid", "sphere_solid", "treatment_names", "treatment_options",
    "body_treatment_options", "solver_keys", "set_threads", "threads", "ranks",
]

#: Bad input: an unknown key (with a did-you-mean), a wrong type, a value out of range, a missing
#: case file, an output folder that exists (without ``overwrite``) or cannot be made. The message
#: is the one the command line prints after ``error:``. A subclass of ValueError.
CaseError = _core.CaseError
#: The simulation stopped: a non-finite value, or a fluid particle left the domain (the message
#: names the particle, where and when). A subclass of RuntimeError.
SimulationError = _core.SimulationError


# Keys as the command line's --set takes them ------------------------------------------------------

def _toml_value(value: Any, key: str) -> str:
    """A Python value as the text after ``--set key=``: the same text the command line would get."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return value
    if isinstance(value, os.PathLike):
        return _toml_string(os.fspath(value))
    if isinstance(value, dict):
        items = []
        for k, v in value.items():
            text = _toml_string(v) if isinstance(v, str) else _toml_value(v, key)
            items.append(f"{k} = {text}")
        return "{ " + ", ".join(items) + " }"
    if isinstance(value, (np.ndarray, Sequence)):
        return "[" + ", ".join(_toml_string(v) if isinstance(v, str) else _toml_value(v, key)
                               for v in (value.tolist() if isinstance(value, np.ndarray) else value)) + "]"
    raise CaseError(f"key '{key}': a value of type {type(value).__name__} ({value!r}) cannot be given; "
                    "expected a number, bool, string or list")


def _toml_string(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _assignments(keys: Dict[str, Any]) -> List[str]:
    return [f"{k}={_toml_value(v, k)}" for k, v in keys.items()]


# Cases ---------------------------------------------------------------------------------------------

def cases() -> List[str]:
    """The shipped cases (the apps' names)."""
    return list(_core.case_names())


def case_keys(case: str) -> List[dict]:
    """Every key of a case: dicts with key, type, default, unit, description (and min/max, choices)."""
    return _core.case_keys(case)


def case_help(case: str) -> str:
    """The case's description and its keys, as ``<app> --help`` lists them."""
    return _core.case_help(case)


def case_values(case: str, case_file: Optional[os.PathLike] = None, **keys: Any) -> Dict[str, Any]:
    """The effective value of every key (defaults < case file < keys), checked as a run checks them."""
    return _core.case_values(case, None if case_file is None else os.fspath(case_file), _assignments(keys))


class Series:
    """One time series file (``probes.csv``, ``penetration.csv``, ...): a float64 NumPy array per
    column, ``series["t"]``, ``series["depth"]``; ``series.columns``; ``series.array`` is the whole
    table (rows x columns). ``series.where(body=0)`` keeps the rows of one body (``bodies.csv``)."""

    def __init__(self, columns: List[str], array: np.ndarray, path: Optional[pathlib.Path] = None):
        self.columns = list(columns)
        self.array = array
        self.path = path

    @classmethod
    def load(cls, path: os.PathLike) -> "Series":
        path = pathlib.Path(path)
        with open(path) as f:
            header = f.readline().strip().split(",")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a series with no rows yet: "empty input"
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
        if data.size == 0:
            data = np.zeros((0, len(header)))
        return cls(header, data, path)

    def __getitem__(self, column: str) -> np.ndarray:
        try:
            k = self.columns.index(column)
        except ValueError:
            raise KeyError(f"no column '{column}' in {self.path or 'the series'} (columns: {', '.join(self.columns)})")
        return self.array[:, k]

    def __contains__(self, column: str) -> bool:
        return column in self.columns

    def __len__(self) -> int:
        return self.array.shape[0]

    def keys(self) -> List[str]:
        return list(self.columns)

    def where(self, **equal: float) -> "Series":
        mask = np.ones(len(self), dtype=bool)
        for column, value in equal.items():
            mask &= self[column] == value
        return Series(self.columns, self.array[mask], self.path)

    def __repr__(self) -> str:
        return f"Series({', '.join(self.columns)}; {len(self)} rows)"


def _read_toml(path: pathlib.Path) -> Dict[str, Any]:
    try:
        import tomllib  # Python 3.11
    except ImportError:  # pragma: no cover - older Pythons: the flat files the runner writes
        out: Dict[str, Any] = {}
        table = out
        for line in path.read_text().splitlines():
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            if line.startswith("["):
                table = out.setdefault(line.strip("[]").strip(), {})
                continue
            k, _, v = line.partition("=")
            v = v.strip()
            try:
                table[k.strip()] = int(v) if v.lstrip("-").isdigit() else float(v)
            except ValueError:
                table[k.strip()] = {"true": True, "false": False}.get(v, v.strip('"'))
        return out
    with open(path, "rb") as f:
        return tomllib.load(f)


class Result:
    """What a run left in its output folder.

    ``out``: the folder; ``paths``: every file in it by name (``paths["penetration.csv"]``);
    ``series``: every time series by its file's stem (``series["penetration"]``, also
    ``result.penetration``, ``result.probes``, ``result.bodies``, ``result.front``, ...),
    each a :class:`Series`; ``summary``: summary.toml as a dict (particles, steps,
    wall_seconds, ...); ``case``: case.toml, the effective case (nested by table);
    ``validation``: validation.toml where the case writes one; ``code``: the app's exit code
    (0 done, 3 stopped by the simulation, 130 interrupted)."""

    def __init__(self, case: str, out: pathlib.Path, code: int = 0, failure: str = ""):
        self.case_name = case
        self.out = out
        self.code = code
        self.failure = failure
        self.paths = {p.name: p for p in sorted(out.iterdir()) if p.is_file()} if out.is_dir() else {}
        self.series = {p.stem: Series.load(p) for name, p in self.paths.items() if name.endswith(".csv")}
        self.summary = _read_toml(out / "summary.toml") if "summary.toml" in self.paths else {}
        self.case = _read_toml(out / "case.toml") if "case.toml" in self.paths else {}
        self.validation = _read_toml(out / "validation.toml") if "validation.toml" in self.paths else {}

    def __getattr__(self, name: str) -> Series:
        series = self.__dict__.get("series", {})
        if name in series:
            return series[name]
        raise AttributeError(f"{type(self).__name__} has no attribute '{name}' (time series: {', '.join(series)})")

    def __repr__(self) -> str:
        return f"Result({self.case_name!r}, out={str(self.out)!r}, series={list(self.series)})"


def run(case: str, case_file: Optional[os.PathLike] = None, *, out: Optional[os.PathLike] = None,
        overwrite: bool = False, restart: Optional[os.PathLike] = None, threads: int = 0,
        progress: Optional[Callable[[dict], None]] = None, **keys: Any) -> Result:
    """Runs a shipped case as its app does: ``sph.run("water_entry", out="out/we", dx=0.01,
    **{"body.density": 500})`` is ``water_entry --out out/we --set dx=0.01 --set body.density=500``.

    ``case_file``: a TOML case file (the app's positional argument); ``out``: the output folder
    (default ``out/<case>``, as the app); ``overwrite``: replace a folder that is not empty;
    ``restart``: continue the run stored in that folder (its checkpoint.h5 and case.toml; keys
    may still change e.g. ``end_time``); ``threads``: OpenMP threads (0: the default);
    ``progress``: called every ``output.progress_interval`` wall seconds with a dict (time,
    end_time, step, dt, steps_per_second, particles, eta_seconds) instead of the progress line
    on stderr. Keys with dots go in as ``**{"body.density": 500}``.

    Raises CaseError with the command line's message for bad input, before anything is written;
    SimulationError when the simulation stops (the last state is written; the exception's
    ``result`` holds what the run wrote). The GIL is released while stepping; Ctrl-C stops the
    run at the next step, writes a checkpoint that ``restart=out`` resumes, and raises
    KeyboardInterrupt."""
    r = _core.run_case(case, None if case_file is None else os.fspath(case_file),
                       None if out is None else os.fspath(out), bool(overwrite),
                       None if restart is None else os.fspath(restart), int(threads), _assignments(keys), progress)
    result = Result(case, pathlib.Path(r["dir"]), r["code"], r["failure"])
    if r["code"] == 3:
        error = SimulationError(r["failure"])
        error.result = result
        raise error
    return result


def ranks() -> tuple:
    """``(rank, size)`` of the job mpirun (or srun) started this interpreter in: ``(0, 1)`` on one
    process. Under ``mpirun -np N python3 script.py`` every rank runs the script; ``sph.run``
    then runs the case over all N (each rank calls it alike, rank 0 writes the files, and every
    rank returns the same Result once they are written), and a script prints from rank 0 only
    (docs/parallel.md). ``Simulation2D``/``Simulation3D`` run on one process and refuse a job of
    several ranks."""
    return tuple(_core.ranks())


# The library -----------------------------------------------------------------------------------------

def box_tank(lo: Sequence[float], hi: Sequence[float], thickness: float):
    """A closed box tank [lo, hi] (2 or 3 numbers each): the solid is a shell of that thickness around it."""
    return (_core.box_tank_2d if len(lo) == 2 else _core.box_tank_3d)(list(lo), list(hi), float(thickness))


def polygon_tank(polygon: Sequence[Sequence[float]], thickness: float):
    """2D: a tank whose inside is the polygon; the solid is a shell of that thickness outside it."""
    return _core.polygon_tank([list(p) for p in polygon], float(thickness))


def polygon_solid(polygon: Sequence[Sequence[float]]):
    """2D: a solid filling the polygon (an obstacle)."""
    return _core.polygon_solid([list(p) for p in polygon])


def circle_solid(centre: Sequence[float], radius: float, spacing: float):
    """2D: a solid disc; its outline has a vertex about every ``spacing`` (use dx)."""
    return _core.circle_solid(list(centre), float(radius), float(spacing))


def box_solid(lo: Sequence[float], hi: Sequence[float]):
    """A solid box [lo, hi] (2D or 3D), e.g. a fixed obstacle."""
    return (_core.box_solid_2d if len(lo) == 2 else _core.box_solid_3d)(list(lo), list(hi))


def sphere_solid(centre: Sequence[float], radius: float):
    """3D: a solid ball."""
    return _core.sphere_solid(list(centre), float(radius))


def treatment_names(dimension: int = 0) -> List[str]:
    """The boundary treatments by name (those that exist in ``dimension``, 0: all)."""
    return list(_core.treatment_names(dimension))


def treatment_options() -> List[dict]:
    """Every option of the treatments: key, the treatments that read it, choices or range, default."""
    return _core.treatment_options()


def body_treatment_options() -> Dict[str, Any]:
    """The coupled_dynamic options measured best on rigid bodies (coupling::body_treatment_options()):
    the default ``options`` of :meth:`Simulation2D.add_body`."""
    return dict(_core.body_treatment_options())


def solver_keys(dimension: int = 2) -> str:
    """The keys a Simulation2D/3D takes (the cases' shared keys), with defaults, units and ranges."""
    return _core.solver_keys(dimension)


def set_threads(n: int) -> None:
    """OpenMP threads for the steps that follow (the default: OMP_NUM_THREADS, or every core)."""
    _core.set_threads(int(n))


def threads() -> int:
    return int(_core.threads())


class Body:
    """A rigid body of a simulation (:meth:`Simulation2D.add_body`): ``index`` (its boundary
    index, the particles' ``body`` value), ``name``, ``kinematic``; ``state()`` its pose, velocity
    and the fluid's load at the last stage (``centre``, ``angle`` (2D) or ``rotation`` (3D, a
    quaternion w, x, y, z), ``velocity``, ``omega``, ``force``, ``torque``; per metre of depth in
    2D); ``centre``, ``angle``, ``velocity``, ``force`` read the same."""

    def __init__(self, sim: "_Simulation", body):
        self._sim = sim
        self._body = body
        self.index = body.index
        self.name = body.name
        self.kinematic = body.kinematic

    def state(self) -> Dict[str, Any]:
        return self._sim._core.body_state(self._body)

    def _get(self, k):
        v = self.state()[k]
        return np.array(v) if isinstance(v, list) else v

    centre = property(lambda self: self._get("centre"))
    velocity = property(lambda self: self._get("velocity"))
    force = property(lambda self: self._get("force"))
    torque = property(lambda self: self._get("torque"))
    omega = property(lambda self: self._get("omega"))
    angle = property(lambda self: self._get("angle"))
    rotation = property(lambda self: self._get("rotation"))

    def __repr__(self) -> str:
        return f"Body({self.name!r}, index={self.index}{', kinematic' if self.kinematic else ''})"


class _Simulation:
    _Core = None
    dimension = 0

    def __init__(self, domain: Optional[Sequence[Sequence[float]]] = None, **keys: Any):
        lo = hi = None
        if domain is not None:
            lo, hi = (list(map(float, domain[0])), list(map(float, domain[1])))
        self._core = self._Core(_assignments(keys), lo, hi)
        self.bodies: List[Body] = []

    # Settings
    dx = property(lambda self: self._core.dx)
    h = property(lambda self: self._core.h)
    rho0 = property(lambda self: self._core.rho0)
    c0 = property(lambda self: self._core.c0)
    gravity = property(lambda self: np.array(self._core.gravity))

    def key(self, name: str):
        """The value of one of the keys the simulation was made with (its default if not given)."""
        return self._core.key(name)

    # Building
    def add_wall(self, name: str, solid, treatment: Optional[str] = None, **options: Any) -> int:
        """A fixed wall whose particles ``treatment`` lays now in ``solid`` (default: the
        ``boundary`` key); ``options`` are the treatment's (sph.treatment_options()), over the
        simulation's keys. Returns its boundary index."""
        return self._core.add_wall(name, solid, treatment, options)

    def add_static_box(self, lo: Sequence[float], hi: Sequence[float]) -> None:
        """A static box in the Bullet world that bodies touch by contact (a tank wall for Bullet)."""
        self._core.add_static_box(list(lo), list(hi))

    def add_body(self, name: str, shape: str, *, size=None, radius=None, vertices=None, mass=None,
                 density=None, inertia=None, centre=None, angle=None, rotation=None, velocity=None,
                 omega=None, treatment: str = "coupled_dynamic", options: Optional[Dict[str, Any]] = None,
                 pose: Optional[Callable] = None) -> Body:
        """A Bullet rigid body coupled two-way with the fluid.

        ``shape``: 2D ``"box"`` (``size=(w, h)``), ``"circle"`` (``radius``), ``"polygon"``
        (``vertices``, convex, in the lab frame: the body's centre is their centroid); 3D
        ``"box"`` (``size=(lx, ly, lz)``), ``"sphere"`` (``radius``). ``mass`` or ``density``
        (per metre of depth in 2D); ``inertia`` overrides the shape's (2D: one number about z;
        3D: three principal moments). ``centre``, ``angle`` (2D, rad) or ``rotation`` (3D,
        quaternion w, x, y, z), ``velocity``, ``omega``: the start. ``treatment`` lays its
        particles with ``options`` over sph.body_treatment_options().

        ``pose``: a kinematic body instead, following ``pose(t)`` which returns ``(centre, angle)``
        (3D: ``(centre, quaternion)``) or ``(centre, angle, velocity, omega)``; without the
        velocities they are taken as central differences of ``pose``. It is called with the GIL
        held from inside the steps, at each stage's time."""
        if angle is not None and rotation is not None:
            raise ValueError("give angle (2D) or rotation (3D), not both")
        if pose is not None and centre is None:
            # A kinematic body starts where its function puts it now.
            start = pose(self.time)
            centre = start[0]
            if self.dimension == 2 and angle is None:
                angle = start[1]
            if self.dimension == 3 and rotation is None:
                rotation = start[1]
        rot = None
        if angle is not None:
            rot = [float(angle)]
        elif rotation is not None:
            rot = [float(x) for x in rotation]
        as_list = lambda v: None if v is None else [float(x) for x in np.atleast_1d(v)]
        b = self._core.add_rigid_body(
            name, shape, as_list(size), None if radius is None else float(radius),
            None if vertices is None else [[float(c) for c in p] for p in vertices],
            None if mass is None else float(mass), None if density is None else float(density),
            as_list(inertia), as_list(centre), rot, as_list(velocity), as_list(omega), treatment,
            None if options is None else dict(options), pose)
        body = Body(self, b)
        self.bodies.append(body)
        return body

    def fill_box(self, lo: Sequence[float], hi: Sequence[float]) -> int:
        """Fluid on the lattice in the box [lo, hi], outside every wall and body added so far;
        returns the number of particles added."""
        return self._core.fill_box([float(x) for x in lo], [float(x) for x in hi])

    def fill_polygon(self, region: Sequence[Sequence[float]]) -> int:
        """2D: fluid in the polygon, outside every wall and body added so far."""
        return self._core.fill_polygon([[float(c) for c in p] for p in region])

    def set_hydrostatic(self, surface: float) -> None:
        """Hydrostatic pressure and density in the fluid below the free surface at that height."""
        self._core.set_hydrostatic(float(surface))

    def initialize(self) -> None:
        """Prepares the first step (step() and run_until() call it when needed). Started by
        mpirun over several ranks, splits the case among them: every rank builds it alike, and
        from here on each holds its own region (see ``root``)."""
        self._core.initialize()

    # Stepping
    def step(self, n: int = 1) -> None:
        """Advances n time steps (the GIL released). Raises SimulationError when the simulation stops."""
        self._core.advance(math.inf, int(n), None, 1.0)

    def run_until(self, t: float, progress: Optional[Callable[[float, int], None]] = None,
                  every: float = 1.0) -> int:
        """Steps until time t (the GIL released); ``progress(time, step)`` every ``every`` wall
        seconds. Ctrl-C stops at the next step (KeyboardInterrupt). Returns the steps taken."""
        return self._core.advance(float(t), -1, progress, float(every))

    time = property(lambda self: self._core.time)
    step_count = property(lambda self: self._core.step_count)
    last_dt = property(lambda self: self._core.last_dt)
    failure = property(lambda self: self._core.failure)
    size = property(lambda self: self._core.size,
                    doc="particles this process holds (over several ranks: its own and its copies of the others')")
    fluid_count = property(lambda self: self._core.fluid_count)
    own_count = property(lambda self: self._core.own_count,
                         doc="this rank's own particles (all of them on one process); the ranks' own_count sum to the whole")
    root = property(lambda self: self._core.root,
                    doc="whether this process is rank 0, the one that writes files (True on one process)")
    boundary_names = property(lambda self: self._core.boundary_names)

    @property
    def phase_times(self) -> Dict[str, float]:
        """Wall seconds in each phase of the steps since initialize() or reset_phase_times():
        neighbours, virtual_update, fluid_sums, boundary_forces, integration, bodies, crossings
        (as the apps' summary.toml [phases])."""
        return dict(self._core.phase_times)

    def reset_phase_times(self) -> None:
        self._core.reset_phase_times()

    def fluid_inside_walls(self) -> int:
        return self._core.fluid_inside_walls()

    # Fields: zero-copy views
    def field(self, name: str) -> np.ndarray:
        """A zero-copy NumPy view of one particle field: ``x``, ``v``, ``normal`` (n x D, float64),
        ``rho``, ``p``, ``m`` (n, float64), ``kind`` (n, uint8: 0 fluid, 1 repulsive, 2 ghost,
        3 dynamic), ``body`` (n, int32: -1 fluid, else the boundary index), ``id`` (n, uint32:
        stable over reorders), ``own`` (n, bool, a copy: whether this rank owns the particle;
        over several ranks the fields are this rank's particles and its copies of its
        neighbours', all True on one process). Valid until the next step(), run_until(), fill_*() or add_*():
        a step reorders the particles (by cell) and adding particles may move the arrays, and a
        view then shows stale or freed memory. Writable: a change between steps is seen by the
        next step. Take ``.copy()`` to keep values."""
        return self._core._view(name)

    x = property(lambda self: self.field("x"), doc="positions (n x D view; see field())")
    v = property(lambda self: self.field("v"), doc="velocities (n x D view; see field())")
    rho = property(lambda self: self.field("rho"), doc="densities (view; see field())")
    p = property(lambda self: self.field("p"), doc="pressures (view; see field())")
    m = property(lambda self: self.field("m"), doc="masses (view; see field())")
    kind = property(lambda self: self.field("kind"), doc="kinds (uint8 view; see field())")
    body = property(lambda self: self.field("body"), doc="owning boundary, -1 for fluid (int32 view)")
    id = property(lambda self: self.field("id"), doc="stable particle ids (uint32 view)")

    def fields(self) -> Dict[str, np.ndarray]:
        """Copies of every field, safe to keep across steps."""
        return {k: self.field(k).copy() for k in ("x", "v", "rho", "p", "m", "kind", "body", "id")}

    own = property(lambda self: self.field("own"), doc="this rank's own particles (bool copy; see field())")

    def probe(self, points) -> np.ndarray:
        """Pressure at each point (Shepard average over fluid particles; 0 where none is within 2h).
        Over several ranks every rank calls it alike and gets the same values."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        return np.array(self._core.probe(pts.tolist()))

    # Files
    def write_snapshot(self, path: os.PathLike) -> None:
        """An HDF5 snapshot of the particles (the apps' snapshots/step_*.h5 format). Over several
        ranks every rank calls it alike and rank 0 writes the whole run."""
        self._core.write_snapshot(os.fspath(path))

    def write_checkpoint(self, path: os.PathLike) -> None:
        """The exact state (particles, clock, bodies' poses, Bullet's contacts) as HDF5. Over
        several ranks every rank calls it alike and rank 0 writes the whole run, which any
        number of ranks reads back."""
        self._core.write_checkpoint(os.fspath(path))

    def read_checkpoint(self, path: os.PathLike) -> None:
        """Continues from a checkpoint: call on a simulation built as the one that wrote it,
        before its first step (on any number of ranks, every rank alike)."""
        self._core.read_checkpoint(os.fspath(path))

    def __repr__(self) -> str:
        return (f"{type(self).__name__}(dx={self.dx}, {self.size} particles, {self.fluid_count} fluid, "
                f"t={self.time:.6g} s, step {self.step_count})")


class Simulation2D(_Simulation):
    """A 2D simulation: ``Simulation2D(domain=((x0, y0), (x1, y1)), dx=0.01, c0=20, ...)``.

    The keys are the cases' shared keys (``sph.solver_keys(2)``: dx, kernel, c0, time_scheme,
    boundary, the treatments' options, ...) with the same defaults, checks and messages; keys with
    dots go in as ``**{"key.sub": v}``. A fluid particle outside ``domain`` stops the run."""
    _Core = _core.Simulation2D
    dimension = 2


class Simulation3D(_Simulation):
    """A 3D simulation (gravity along -z); keys as Simulation2D's (``sph.solver_keys(3)``)."""
    _Core = _core.Simulation3D
    dimension = 3
