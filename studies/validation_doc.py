#!/usr/bin/env python3
"""Writes docs/validation.md from the runs of studies/validate.sh (stdout).

usage: validation_doc.py OUT SECONDS LOAD_BEFORE LOAD_AFTER
OUT holds the runs and the tables the case scripts printed (OUT/<case>.md). The text around the
tables says what each case is, what it is compared with and which test bounds it in CI; every
number in this document is in a table or figure the command made.
"""
import glob
import os
import subprocess
import sys
import tomllib

FIG = "figures/validation"

# What the water entry's tables show. Every number is one the study's tables above print.
WATER_ENTRY_FINDINGS = """**What the study shows.**

- *The references.* Sun et al.'s SPH and their BEM solution agree within 0.025 D to t* = 1.0
  (0.003 D at t* = 1.0) and part after it, by 0.16 D at t* = 1.75, the SPH curve below. Greenhow &
  Lin's last point, (1.88, 2.72), sits with the BEM curve. So to t* = 1.0 the depth is known to
  about 0.025 D; past it the two references disagree by more than the default's runs differ from
  either.
- *To t* = 1.0 every run is within the references' spread, and the depth does not move one way
  with dx.* At t* = 1.0 it reads 1.718, 1.736, 1.756 at D/dx = 11, 22, 44 in the default tank and
  {NARROW_T1} in the tank half as long: it rises to D/dx = 44 and falls back at 88,
  so the sequence has no observed order there and no extrapolation is given. The changes,
  0.01-0.02 D, are within the 0.025 D by which the two references differ; so is the RMS against
  Sun et al.'s SPH to t* = 1.0 (0.0193, 0.0132, 0.0071 of the depth at D/dx = 11, 22, 44). Early
  on every run lags Sun et al.'s SPH (0.525-0.543 against 0.563 at t* = 0.25, BEM 0.547): the SPH
  free surface is diffuse over about a particle spacing, so first contact is resolved to about
  dx / V0 (the `body.gap = dx/2` row: a contact made in flight moves the whole curve, by 0.05 D
  at t* = 1.9).
- *The D/dx = 88 run let 4 fluid particles into a solid* between t* = 0.86 and 1.03 (its "ever
  inside"; none were inside at its end): the default treatment's only crossing in this study,
  at its finest spacing, and not yet explained.
- *After t* = 1.0 the depth grows with resolution* by 0.03-0.06 D per halving, with no sign yet
  of the asymptotic range (observed order 0.1-0.5, so the Richardson value with the observed order
  is not to be trusted; the column with p = 1 assumes the order of the artificial viscosity, whose
  kinematic viscosity alpha c0 h / 8 halves with dx). The one-change rows say why: halving alpha
  at D/dx = 22 deepens the cylinder by 0.032 D at t* = 1.9, two thirds of what halving dx does
  (0.047 D), and alpha = 0.02 adds only 0.009 D more. The larger brake is the soft repulsion of
  eq (15): at half its strength (`repulsion_scale = 0.5`) the cylinder goes 0.107 D deeper at
  t* = 1.9, and doubling c0 to 80 m/s, which makes the repulsion four times and the artificial
  viscosity twice as strong, brakes it by 0.20 D. Both act within about a particle spacing of
  the body, so both fade as dx falls: the growth of the depth with resolution is theirs. generalized_wall,
  which has no repulsion but a contact spring, brakes more still (its row). The time scheme
  (0.003 D) and a deeper tank (0.006 D) do not matter; a tank half as long does a little
  (0.018 D at t* = 1.0, 0.037 D at 1.9), and the 1.0 m x 0.3 m tank other codes use does more
  (0.09 D at t* = 1.9, the cylinder then within half a diameter of the floor). The body's mass,
  exact in the code (rho pi D^2 / 4, not counted from particles), moves the late depth as much
  as anything: 5% heavier, 0.09 D deeper at t* = 1.9, so a reference's late depth is only as good
  as its body's density.
- *So the late-time reference is not Sun et al.'s SPH curve.* From D/dx = 11 to 44 our depth
  moves away from it toward the BEM curve and the experiment's last point (the extrapolation
  with p = 1 reads 2.70 at t* = 1.9, the experiment 2.72 at 1.88), and the one-change rows tie
  that motion to dissipation that fades with dx; Sun et al.'s own SPH and BEM differ by more than
  our D/dx = 44 run differs from either, and their SPH, at D/dx = 200, carries such dissipation
  of its own. The app therefore prints the RMS against Sun et al.'s SPH
  over t* in [0, 1.0], where the references agree, beside the one over [0, 1.9]; the validation
  test bounds the first and asks the late depth to lie within the band the two references span.
- *Not settled*: Sun et al.'s tank and the resolution of their BEM solution are not in the
  digitised data. Whether the late depth goes on growing past D/dx = 44 needs D/dx = 88 to
  t* = 1.9, not run on this machine (the run to t* = 1.0 took the time in its row).
"""


def table(out, name):
    path = os.path.join(out, name + ".md")
    return open(path).read().strip() if os.path.exists(path) else "(not run)"


def wall_seconds(paths):
    total = 0.0
    for p in paths:
        for s in glob.glob(os.path.join(p, "summary*.toml")):
            with open(s, "rb") as f:
                total += tomllib.load(f).get("wall_seconds", 0.0)
    return total


# The runs' values the findings quote (depth/D, or its change from base_22 where a run is named
# with a "+"), checked against the runs each time the page is written: text is not regenerated,
# so a rerun that moves one of them marks the findings as stale instead of leaving them wrong.
QUOTED = {("base_11", 1.0): 1.718, ("base_22", 1.0): 1.736, ("base_44", 1.0): 1.756,
          ("base_11", 1.9): 2.547, ("base_22", 1.9): 2.605, ("base_44", 1.9): 2.652,
          ("+rs_0.5_22", 1.9): 0.107, ("+alpha_0.04_22", 1.9): 0.032, ("+alpha_0.02_22", 1.9): 0.041,
          ("+c0_80_22", 1.9): -0.202, ("+density_1050_22", 1.9): 0.090, ("+narrow_22", 1.0): -0.018,
          ("+narrow_22", 1.9): -0.037, ("+small_22", 1.9): -0.089, ("+gap_22", 1.9): -0.049,
          ("+deep_22", 1.9): 0.006, ("+pc_22", 1.9): -0.003}


def stale_quotes(out):
    """The quoted values the runs in OUT no longer give (to the third decimal), as text."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "water_entry"))
    import convergence
    runs = {}
    wrong = []
    for (name, t), quoted in QUOTED.items():
        for n in (name.lstrip("+"), "base_22"):
            if n not in runs and os.path.isdir(os.path.join(out, n)):
                runs[n] = convergence.load(out, n)
        run, base = runs.get(name.lstrip("+")), runs.get("base_22")
        if not run or (name.startswith("+") and not base):
            wrong.append(f"{name.lstrip('+')} (not run)")
            continue
        got = convergence.interp(*run, t) - (convergence.interp(*base, t) if name.startswith("+") else 0)
        if abs(round(got, 3) - quoted) > 1e-9:
            wrong.append(f"{name.lstrip('+')} at t* = {t}: {got:+.3f}, the text {quoted:+.3f}")
    return wrong


def narrow_t1(out):
    """depth/D at t* = 1.0 of the narrow-tank runs, "a, b, c at D/dx = 22, 44, 88"."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "water_entry"))
    import convergence
    got = []
    for n in ("narrow_22", "narrow_44", "narrow_88"):
        r = convergence.load(out, n) if os.path.isdir(os.path.join(out, n)) else None
        if r:
            got.append((n.split("_")[1], convergence.interp(*r, 1.0)))
    if not got:
        return "not run"
    return ", ".join(f"{d:.3f}" for _, d in got) + " at D/dx = " + ", ".join(k for k, _ in got)


def figure(name, alt):
    return f"![{alt}]({FIG}/{name})" if os.path.exists(os.path.join("docs", FIG, name)) else ""


# The page's sections in order: name (as studies/validate.sh takes it), the runs whose time
# stepping it counts, and the function that writes its text.
SECTION_RUNS = {
    "water_entry": lambda out: glob.glob(os.path.join(out, "water_entry", "*")),
    "dam_break": lambda out: glob.glob(os.path.join(out, "res_*")),
    "obstacle": lambda out: glob.glob(os.path.join(out, "obstacle_*")),
    "still_water": lambda out: glob.glob(os.path.join(out, "still_water_*")),
    "dam_break_3d": lambda out: [os.path.join(out, "d3b_default")] + glob.glob(os.path.join(out, "d3b_dx*")),
    "turbulence": lambda out: glob.glob(os.path.join(out, "turbulence", "*")),
}
MARK = "<!-- section: {} -->"


def water_entry_section(out):
    findings = WATER_ENTRY_FINDINGS.replace("{NARROW_T1}", narrow_t1(os.path.join(out, "water_entry")))
    stale = stale_quotes(os.path.join(out, "water_entry"))
    if stale:
        print("validation_doc.py: the water entry's findings quote values these runs do not give: " +
              "; ".join(stale), file=sys.stderr)
        findings = ("> **Stale.** The text below quotes values these runs no longer give (" +
                    "; ".join(stale) + "): read the tables, not the text.\n\n" + findings)
    return f"""## Water entry of a cylinder (paper section 5.3)

A cylinder, D = 0.11 m, neutrally buoyant, enters still water at 2.955 m/s (Greenhow & Lin 1983),
two-way coupled with Bullet. The quantity is the depth of its lowest point below the undisturbed
surface, over t* = t sqrt(g/D) from first contact. The references are digitised curves from Sun et
al. 2018 (Appl. Ocean Res.): their delta+-SPH at D/dx = 200, their BEM solution, and Greenhow &
Lin's points as they re-plot them (`data/experiments/`, sources in each file's first line). The
digitisation's step is 1/192 D in depth and 1/312 in t*; two of the experiment's points lie beyond
free flight and are not used.

The study (`studies/water_entry/convergence.sh`, tables by `studies/water_entry/convergence.py`):
the default case (water 2.0 m long and 0.5 m deep) at D/dx = 11, 22 (the default dx) and 44 to
t* = 1.9; a tank half as long (water 1.0 m long, 0.5 m deep), where D/dx = 88 fits this machine,
at D/dx = 22 to t* = 1.9 and at 44 and 88 to t* = 1.0; then one change at a time at D/dx = 22.
Each row's keys are in its run's `case.toml`.

{figure("water_entry_convergence.png", "depth/D against t* at each resolution, the extrapolation and the references")}

{table(out, "water_entry")}

{findings}

In CI: `tests/validation/test_water_entry.cpp` runs D/dx = 11 and bounds its error against the
reference this study supports (the bound and its reason are beside the assertion).
"""


def dam_break_section(out):
    return f"""## Dam break (Buchner 2002; paper section 5.1)

A water column 0.6 m high and 1.2 m long collapses in a tank 3.22 m long. The wall pressure P1 at
0.16 m on the right wall, as p* = p / (rho g H) over t* = t sqrt(g/H), is compared window by window
with De Courcy et al. 2024's delta-SPH at H/dx = 400 read at the same height (the converged 2D
answer there), and Buchner's experiment at its own probes. The default walls (`generalized_wall`)
at dx = 0.02, 0.01 and 0.005 m to t* = 5.66.

{table(out, "dam_break")}

{figure("dam_break_P1.png", "P1 against t* at dx = 0.01 m")}
{figure("dam_break_P2.png", "P2 against t* at dx = 0.01 m")}
{figure("dam_break_fields.png", "the pressure field at dx = 0.01 m")}

In CI: `tests/validation/test_dam_break.cpp` (P1 at dx = 0.02 m against De Courcy et al.'s windows)
and `tests/validation/test_dam_break_near_wall.cpp`.
"""


def obstacle_section(out):
    return f"""## Dam break against a sharp-edged obstacle (paper section 5.2)

No measured pressures exist for this case (`../shared/data/README.md`): the runs are compared with
each other in dx, and for fluid inside the walls or the obstacle. The default walls at dx = 0.04,
0.02 and 0.01 m (the default) to 1.7 s.

{table(out, "obstacle")}

{figure("dam_break_obstacle_P1.png", "P1 at each dx")}
{figure("dam_break_obstacle_fields.png", "pressure fields at the paper's Figure 12 times, dx = 0.01 m")}

In CI: `tests/validation/test_dam_break_obstacle.cpp` (a regression test at a coarse dx: its bounds
are of this code's own runs, there being no data).
"""


def still_water_section(out):
    return f"""## Still water

The dam break's column at rest in a closed tank for 2 s with every treatment: the floor must carry
the water's weight, the probe read the hydrostatic pressure at its depth, the acoustic ringing of
the start decay, and no particle enter a wall.

{table(out, "still_water")}

In CI: `tests/validation/test_still_water_treatments.cpp` and `test_still_water_long.cpp`.
"""


def dam_break_3d_section(out):
    return f"""## SPHERIC Test 2 in 3D (Kleefsman et al. 2005)

The default case (dx = 0.04 m, `generalized_wall` with its surface contact, the wall's own
velocity in the continuity sum and no wall artificial viscosity) to the benchmark's 6 s, against
the MARIN experiment's pressures on the box and water heights (peaks of the 10 ms running mean,
means after the impact). `docs/dam_break_3d.md` compares the walls and discusses the first
impact.

{table(out, "dam_break_3d")}

{figure("dam_break_3d_P1.png", "P1 on the box's face against the experiment")}
{figure("dam_break_3d_H2.png", "water height H2 against the experiment")}

### Convergence in dx

The shipped defaults at dx = 0.05, 0.04, 0.03 and 0.02 m (11 to 28 particles over the column's
depth) to 2 s, past the first impact, the wave the left wall sends back and the box's second
loading (the dx = 0.04 m run is the default run above, read to 2 s). The column holds the
benchmark's volume at every dx (`column.fill = "fitted"`, `docs/dam_break_3d.md`, *On the
lattice*); the tank and the box stand on the lattice, within dx/2 of the benchmark's faces.
Made by `studies/dam_break_3d/convergence.py` from the runs.

{table(out, "dam_break_3d_convergence")}

{"".join(figure(f"dam_break_3d_conv_{k}.png", f"{k} at four dx against the experiment") + chr(10)
          for k in ["P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "H1", "H2", "H3", "H4"])}
In CI: `tests/validation/test_dam_break_3d.cpp` at dx = 0.05 and 0.04 m to 1 s; its bounds and
their reasons are written beside them.
"""


def turbulence_section(out):
    return f"""## Turbulence models (paper section 2)

The eddy viscosity of `turbulence` (`mixing_length`, the paper's RANS model read as Prandtl's
mixing length; `sps`, Dalrymple & Rogers 2006; docs/design.md, *Turbulence*) against `off`, one
change at a time: each case at its shipped defaults with only `turbulence` and dx set, at two
resolutions (`studies/turbulence/run.sh`, tables by `studies/turbulence/table.py`). The dam
break's P1 and P2 are measured as in its section; the surge front (front.csv) against
TrixiParticles' WCSPH at H/dx = 40, the only front reference in `data/experiments`; the kinetic
energy (energy.csv) over m g H with m the column's mass per metre, before the impact (t* = 2.0)
and after it. Cost is wall seconds per step of each run, made one at a time: a measure of cost
with whatever else the machine ran, not a benchmark.

{table(out, "turbulence")}

{turbulence_findings(os.path.join(out, "turbulence"))}
In CI: `tests/unit/test_turbulence.cpp` (the strain rate and eddy viscosity on exact fields in
2D and 3D, next to each treatment's walls, momentum conserved, a Poiseuille flow with the model
on).
"""


def turbulence_findings(runs):
    """The turbulence study's findings, written by studies/turbulence/table.py from its runs."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "turbulence_table", os.path.join(os.path.dirname(os.path.abspath(__file__)), "turbulence", "table.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.findings(runs)


SECTIONS = {"water_entry": water_entry_section, "dam_break": dam_break_section, "obstacle": obstacle_section,
            "still_water": still_water_section, "dam_break_3d": dam_break_3d_section,
            "turbulence": turbulence_section}


def provenance(out, name, commit):
    # The commits the runs were made at (each run's `commit`, studies/study_lib.sh); the page's
    # for a run that has none.
    made = set()
    for run in SECTION_RUNS[name](out):
        path = os.path.join(run, "commit")
        made.add(open(path).read().strip() if os.path.exists(path) else commit)
    commit = "`, `".join(sorted(made)) or commit
    return (f"*Runs made at commit `{commit}` on the project's two-core machine; their time stepping took "
            f"{wall_seconds(SECTION_RUNS[name](out)):.0f} s of wall time (each run's `summary.toml`, which also "
            "gives its threads; with other runs sharing the machine: a measure of cost, not a benchmark).*")


def section(out, name, commit):
    text = SECTIONS[name](out)
    heading, rest = text.split("\n", 1)
    return f"{MARK.format(name)}\n{heading}\n\n{provenance(out, name, commit)}\n{rest}"


def header(seconds, before, after, names):
    return f"""# Validation

This page is written by one command, from the repository root after building:

```sh
studies/validate.sh build            # the runs go to out/validate; a second call resumes
studies/validate.sh build out/validate turbulence   # one section's runs, and only its text
```

Every table and figure below comes from its runs, made with each case's shipped defaults: only
`dx`, `end_time` and the keys a row names are set on the command line (each case's defaults and
why: `<app> --help`, `docs/time_schemes.md` for the time scheme each case ships with). The tests
that bound these numbers in CI run coarser versions of the same cases; each section names them,
and says the commit its runs were made at and what they cost. The last invocation, which made what
was missing and wrote {"every section" if len(names) == len(SECTIONS) else "the section " + ", ".join(names)}, took {int(seconds)} s (load average {before} before,
{after} after).
"""


def split_page(text):
    """The page's sections by name (the text from each section's mark to the next)."""
    parts = {}
    pieces = text.split("<!-- section: ")
    for piece in pieces[1:]:
        name, body = piece.split(" -->", 1)
        parts[name] = MARK.format(name) + body.rstrip("\n") + "\n"
    return parts


def main():
    out, seconds, before, after = sys.argv[1:5]
    names = sys.argv[5:] or list(SECTIONS)
    bad = [n for n in names if n not in SECTIONS]
    if bad:
        sys.exit(f"validation_doc.py: no section {', '.join(bad)} (sections: {', '.join(SECTIONS)})")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    kept = {}
    if len(names) < len(SECTIONS):
        # One section's runs were made again: the others are kept as the page has them, with the
        # commit each was made at.
        kept = split_page(open(os.path.join("docs", "validation.md")).read())
        missing = [n for n in SECTIONS if n not in names and n not in kept]
        if missing:
            sys.exit("validation_doc.py: docs/validation.md has no section " + ", ".join(missing) +
                     " to keep: make it too")
    w = sys.stdout.write
    w(header(seconds, before, after, names))
    for name in SECTIONS:
        w("\n" + (section(out, name, commit) if name in names else kept[name]))


if __name__ == "__main__":
    main()
