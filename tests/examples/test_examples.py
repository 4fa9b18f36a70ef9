#!/usr/bin/python3
"""Smoke tests of the examples (examples/*): each example's own input, run
short, and the physics a short run can assert.

    test_examples.py CASE BUILD_DIR OUT_DIR

CASE is one of monolayer, showcase, inner-wall-material, granular-workflow.
The inputs are the examples' files, shortened through their index variables
(-var settle, -var duration, ...); a small wrapper input includes them and
writes the final positions with write_dump. Checks:

* every case: the run ends without error; the field file has the grid the
  input asks for and the number of samples and blocks of the shortened run;
  all grains are inside the annulus (centre within the walls and above the
  base, to 5% of sigma); the largest boundary overlap stays below that of a
  free fall from the top of the initial cloud onto the rising base,
  (sqrt(2 g h) + 4 A f) t_c,wall / pi; the energy tallies of the fixes
  leave a non-negative remainder, W_base - D_base - D_inner - D_outer -
  Delta(E_kin + E_pot) >= 0, which is the grain-grain dissipation that
  pair granular does not tally (it cannot be negative: the contacts only
  dissipate);
* monolayer: with equal wall restitution the outer wall, 4.1 times larger
  (R_o/R_i), dissipates more than the inner one: the ratio lies in [2, 8];
* showcase: the engine scene of the same showcase (run short) writes the
  same grid, tools/annulus-plot --compare draws the side-by-side figures of
  the two, and tools/annulus-plot draws the engine's flow, walls and roll
  series figures;
* inner-wall-material: the restitutions come from the potentials/ files
  (0.62 acetal, 0.79 aluminium) into the field file's '# walls:' line, with
  the Eq. 5 value 1 - (R_i/R_o)(1 - e_iw); from the same initial cloud, the
  acetal inner wall dissipates more than the aluminium one, by about the
  ratio of (1 - e^2), 1.64 at equal impact rates and speeds: [1.2, 2.2];
* granular-workflow: fix pour inserts all 661 grains; the fix wall/gran lid
  is touched (some grains in contact, a downward force) and holds (no grain
  centre above the lid minus sigma/2 by more than the overlap bound); the
  fix ave/time files of the package's outputs have their rows, with
  tallies that only grow; the dump has one frame of 661 grains per 0.2 s.
"""
from __future__ import annotations

import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
EXAMPLES = os.path.join(REPO, "examples")
POTENTIALS = os.path.join(REPO, "potentials")
SIGMA = 0.005
GRAVITY = 9.81
MAX_OVERLAP = 0.05          # of sigma: tolerance of the position checks (overlaps in steady vibration < 3%)

sys.path.insert(0, os.path.join(REPO, "tools"))
import annulus  # noqa: E402  (the field-file reader, docs/python.rst)

# A thermo row of a LAMMPS log by column name.
Row = dict[str, float]


class Check:
    def __init__(self) -> None:
        self.failures = []

    def __call__(self, condition: bool, message: str) -> None:
        print(("ok      " if condition else "FAILED  ") + message, flush=True)
        if not condition:
            self.failures.append(message)


def run(command: list[str], cwd: str, log_name: str) -> None:
    with open(os.path.join(cwd, log_name), "w") as log:
        done = subprocess.run(command, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        with open(os.path.join(cwd, log_name)) as log:
            tail = "".join(log.readlines()[-15:])
        raise RuntimeError(f"{' '.join(command)} failed (exit {done.returncode}):\n{tail}")


def run_lammps(build: str, out: str, example: str, input_name: str,
               variables: dict[str, object]) -> str:
    """Runs examples/EXAMPLE/INPUT_NAME from OUT with the variables, through a
    wrapper that writes the final positions; returns the log's path."""
    os.makedirs(out, exist_ok=True)
    wrapper = os.path.join(out, "in.wrapper")
    with open(wrapper, "w") as f:
        f.write(f"include {os.path.join(EXAMPLES, example, input_name)}\n"
                "write_dump all custom final.positions id x y z radius modify sort id\n")
    arguments = ["-var", "potentials", POTENTIALS]
    for key, value in variables.items():
        arguments += ["-var", key, str(value)]
    run([os.path.join(build, "lmp-annulus"), "-in", wrapper, "-log", "log.lammps",
         "-screen", "none"] + arguments, out, "run.out")
    return os.path.join(out, "log.lammps")


def thermo(log: str) -> list[Row]:
    """All thermo rows of all runs of a LAMMPS log (dicts by column name)."""
    rows, header = [], None
    with open(log) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "Step":
                header = parts
                continue
            if header is None or len(parts) != len(header):
                continue
            try:
                rows.append(dict(zip(header, (float(p) for p in parts))))
            except ValueError:
                header = None if line.startswith("Loop time") else header
    return rows


def positions(out: str) -> list[list[float]]:
    with open(os.path.join(out, "final.positions")) as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    return [[float(v) for v in l.split()] for l in lines[start:]]


def check_inside(check: Check, out: str, grains: int, r_inner: float, r_outer: float,
                 z_floor: float, z_ceiling: float = math.inf) -> None:
    atoms = positions(out)
    check(len(atoms) == grains, f"{len(atoms)} grains at the end, {grains} expected")
    tolerance = MAX_OVERLAP * SIGMA
    bad = [a for a in atoms
           if not (r_inner + a[4] - tolerance <= math.hypot(a[1], a[2]) <= r_outer - a[4] + tolerance
                   and z_floor + a[4] - tolerance <= a[3] <= z_ceiling - a[4] + tolerance)]
    check(not bad, f"all grain centres inside the annulus (r from {r_inner} + sigma/2 to "
                   f"{r_outer} - sigma/2, above the base's lowest point{' and below the lid' if math.isfinite(z_ceiling) else ''}, "
                   f"within {MAX_OVERLAP} sigma): {len(bad)} outside")


def check_fields(check: Check, path: str, nr: int, nz: int, r_range: tuple[float, float],
                 z_range: tuple[float, float], samples: int, blocks: int) -> annulus.DataSet:
    ds = annulus.read_fields(path)
    grid = ds.bins.meta["grid"]
    check((ds.nr, ds.nz) == (nr, nz), f"{os.path.basename(path)}: grid {ds.nr} x {ds.nz}, "
                                      f"expected {nr} x {nz}")
    close = lambda a, b: abs(a - b) <= 1e-9 + 1e-6 * abs(b)
    check(close(grid["r_lo"], r_range[0]) and close(grid["r_hi"], r_range[1])
          and close(grid["z_lo"], z_range[0]) and close(grid["z_hi"], z_range[1]),
          f"grid r {grid['r_lo']:g}..{grid['r_hi']:g}, z {grid['z_lo']:g}..{grid['z_hi']:g}, "
          f"expected r {r_range[0]:g}..{r_range[1]:g}, z {z_range[0]:g}..{z_range[1]:g}")
    s = ds.bins.meta["samples"]
    check(s["samples"] == samples and s["blocks"] == blocks,
          f"{s['samples']} samples in {s['blocks']} blocks, expected {samples} in {blocks}")
    return ds


def final_potential(out: str, mass: float = 1.874e-4, gravity: float = 9.81) -> float:
    return mass * gravity * sum(a[3] for a in positions(out))


def check_balance(check: Check, first: Row, last: Row, potential_first: float,
                  potential_last: float) -> None:
    """The tallies' remainder (grain-grain dissipation) between two thermo
    rows is >= 0 (to 1e-3 of the base's work: the elastic energy stored in
    the contacts at either end is not in E_kin + E_pot)."""
    work = last["v_work"] - first["v_work"]
    boundary = sum(last[k] - first[k] for k in ("v_lost_base", "v_lost_inner", "v_lost_outer"))
    change = last["c_kinetic"] - first["c_kinetic"] + potential_last - potential_first
    remainder = work - boundary - change
    check(work > 0 and remainder >= -1e-3 * work,
          f"energy: base work {work:.4g} J, boundary losses {boundary:.4g} J, change of "
          f"E_kin + E_pot {change:.4g} J, remainder (grain-grain dissipation) "
          f"{remainder:.4g} J >= 0")


def check_overlaps(check: Check, rows: list[Row], contacts: str, fall: float, base_speed: float,
                   column: str = "v_overlap") -> None:
    """The largest boundary overlap is below that of a grain falling freely
    from the top of the initial cloud (height fall) onto the base rising at
    base_speed: a Hooke contact of duration t_c reaches at most
    v t_c / pi (damping only lowers it), with the boundary's t_c = sqrt(2)
    times the grain-grain one of the contacts file (m_eff = m against m/2)."""
    t_wall = math.sqrt(2.0) * potential_value(contacts, "contact_time")
    bound = (math.sqrt(2.0 * GRAVITY * fall) + base_speed) * t_wall / math.pi / SIGMA
    largest = max(r[column] for r in rows)
    check(largest < bound, f"largest boundary overlap {largest:.3g} sigma < {bound:.3g} "
                           "(free fall from the top of the cloud onto the rising base)")


def steady_rows(rows: list[Row], first_time: float) -> list[Row]:
    return [r for r in rows if r["Time"] >= first_time - 1e-9]


# --------------------------------------------------------------------------

def monolayer(check: Check, build: str, out: str) -> None:
    settle, duration = 0.1, 0.2
    log = run_lammps(build, out, "monolayer", "in.monolayer",
                     {"settle": settle, "duration": duration})
    rows = thermo(log)
    check_overlaps(check, rows, "hooke_2pct.lmp", 0.06, 4 * 1.12e-3 * 50)
    steady = steady_rows(rows, settle)
    check_balance(check, steady[0], steady[-1], steady[0]["v_potential"], final_potential(out))
    inner = steady[-1]["v_lost_inner"] - steady[0]["v_lost_inner"]
    outer = steady[-1]["v_lost_outer"] - steady[0]["v_lost_outer"]
    ratio = outer / inner if inner > 0 else math.inf
    check(2.0 <= ratio <= 8.0, f"outer/inner wall dissipation {ratio:.3g} in [2, 8] "
                               "(equal restitution, wall areas 4.14 : 1)")
    samples = round(duration / 0.002)
    check_fields(check, os.path.join(out, "fields.txt"), 11, 10, (0.0175, 0.0725), (0.0, 0.05),
                 samples, samples // 10)
    check_inside(check, out, 661, 0.0175, 0.0725, -1.12e-3)


def four_layers(check: Check, build: str, out: str, example: str, input_name: str,
                variables: dict[str, object], settle: float, duration: float,
                block: float) -> tuple[list[Row], annulus.DataSet]:
    variables = dict(variables, settle=settle, duration=duration, block=block,
                     report=block, write=duration)
    log = run_lammps(build, out, example, input_name, variables)
    rows = thermo(log)
    check_overlaps(check, rows, "hooke_5pct.lmp", 0.11, 4 * 0.302 * SIGMA * 50)
    # The first row of the window is the settling run's last (with E_pot);
    # E_pot at the end is that of the final positions.
    steady = steady_rows(rows, settle)
    check_balance(check, steady[0], steady[-1], steady[0]["v_potential"], final_potential(out))
    samples = round(duration / 0.002)
    ds = check_fields(check, os.path.join(out, "fields.txt"), 22, 40, (0.0175, 0.0725),
                      (0.0, 0.1), samples, round(duration / block))
    check_inside(check, out, 2644, 0.0175, 0.0725, -0.302 * SIGMA)
    return rows, ds


def check_walls(check: Check, ds: annulus.DataSet, e_iw: float, e_ow: float) -> None:
    walls = ds.bins.meta["walls"]
    equal = 1.0 - (3.5 / 14.5) * (1.0 - e_iw)
    check(abs(walls["e_iw"] - e_iw) < 1e-9 and abs(walls["e_ow"] - e_ow) < 1e-9
          and abs(walls["e_ow_equal"] - equal) < 1e-4,
          f"walls e_iw {walls['e_iw']:g}, e_ow {walls['e_ow']:g}, Eq. 5 "
          f"{walls['e_ow_equal']:.5g}; expected {e_iw:g}, {e_ow:g}, {equal:.5g}")


def showcase(check: Check, build: str, out: str) -> None:
    lammps = os.path.join(out, "lammps")
    rows, ds = four_layers(check, build, lammps, "showcase", "in.showcase",
                           {"e_inner": 0.2, "e_outer": 0.9}, 0.3, 0.3, 0.05)
    check_walls(check, ds, 0.2, 0.9)
    engine = os.path.join(out, "edmd")
    os.makedirs(engine, exist_ok=True)
    run([os.path.join(build, "annulus-edmd"),
         os.path.join(REPO, "examples", "scenes", "showcase_A.yaml"), "-q", "-o", engine,
         "--set", "run.equilibration={periods: 25}", "--set", "run.averaging={periods: 25}",
         "--set", "binning.block=25"], out, "edmd.out")
    hard = annulus.read_fields(os.path.join(engine, "fields.txt"))
    try:
        ds.same_grid(hard)
        same = True
    except annulus.InputError as error:
        print(error)
        same = False
    check(same, "the engine's showcase scene writes the grid of the LAMMPS input")
    figures = os.path.join(out, "compare")
    run([sys.executable, os.path.join(REPO, "tools", "annulus-plot"),
         os.path.join(lammps, "fields.txt"), "--compare", os.path.join(engine, "fields.txt"),
         "--labels", "soft,hard", "--out", figures], out, "plot.out")
    expected = [f"compare-{k}.png" for k in ("profiles", "band", "maps", "flow")]
    missing = [k for k in expected if not os.path.getsize(os.path.join(figures, k)) > 0]
    check(not missing, f"side-by-side figures {', '.join(expected)} written")
    # The engine's own figures, with those of the walls' down-flux (FILE.z)
    # and of the roll series (FILE.rolls).
    run([sys.executable, os.path.join(REPO, "tools", "annulus-plot"),
         os.path.join(engine, "fields.txt"), "--out", figures, "--prefix", "hard"], out,
        "plot-hard.out")
    expected = [f"hard-{k}.png" for k in ("flow", "walls", "rolls")]
    written = [k for k in expected if os.path.isfile(os.path.join(figures, k)) and
               os.path.getsize(os.path.join(figures, k)) > 0]
    check(written == expected, f"the engine's figures {', '.join(expected)} written")


def potential_value(file: str, name: str) -> float:
    with open(os.path.join(POTENTIALS, file)) as f:
        found = re.search(rf"^variable\s+{name}\s+equal\s+(\S+)\s*$", f.read(), re.M)
    return float(found.group(1))


def inner_wall_material(check: Check, build: str, out: str) -> None:
    e_acetal = potential_value("acetal_taped_wall.lmp", "e_wall_acetal_taped")
    e_aluminium = potential_value("aluminium_wall.lmp", "e_wall_aluminium")
    losses = {}
    for wall, e_iw in (("acetal_taped", e_acetal), ("aluminium", e_aluminium)):
        rows, ds = four_layers(check, build, os.path.join(out, wall), "inner-wall-material",
                               "in.inner-wall-material",
                               {"inner_wall": wall,
                                "showcase": os.path.join(EXAMPLES, "showcase")}, 0.25, 0.15, 0.05)
        check_walls(check, ds, e_iw, e_aluminium)
        losses[wall] = rows[-1]["v_lost_inner"]
    ratio = losses["acetal_taped"] / losses["aluminium"]
    expected = (1 - e_acetal ** 2) / (1 - e_aluminium ** 2)
    check(1.2 <= ratio <= 2.2, f"inner-wall dissipation acetal/aluminium {ratio:.3g} in "
                               f"[1.2, 2.2] ((1 - e^2) ratio {expected:.3g})")


def granular_workflow(check: Check, build: str, out: str) -> None:
    # All grains are in by 0.6 s. The pour ends on a multiple of the dump
    # interval (0.2 s) and of the fix ave/time interval (0.1 s): dump frames
    # and the rows of the single-sample averages at its end and after each
    # interval; the rows of the contact counts (averages over 0.1 s) after
    # each interval only.
    pour_time, duration = 0.6, 0.4
    log = run_lammps(build, out, "granular-workflow", "in.granular-workflow",
                     {"pour_time": pour_time, "duration": duration})
    with open(log) as f:
        text = f.read()
    found = re.search(r"^poured: (\d+) grains of (\d+)", text, re.M)
    check(found is not None and found.group(1) == found.group(2) == "661",
          f"fix pour inserted {found.group(1) if found else '?'} of 661 grains")
    rows = thermo(log)
    lid = 6 * SIGMA
    highest = max(r["v_z_top"] for r in rows if r["Atoms"] > 0)
    check(highest <= lid - (0.5 - MAX_OVERLAP) * SIGMA,
          f"the lid holds: highest centre {highest / SIGMA:.3f} sigma, lid at 6 sigma")
    check_inside(check, out, 661, 0.0175, 0.0725, -1.12e-3, lid)

    def table(name: str) -> list[list[float]]:
        with open(os.path.join(out, name)) as f:
            return [[float(v) for v in line.split()] for line in f if not line.startswith("#")]
    tallies, contacts, rolls = table("tallies.txt"), table("contacts.txt"), table("rolls.txt")
    rows_expected = round(duration / 0.1)
    check(len(tallies) == len(rolls) == rows_expected + 1 and len(contacts) == rows_expected,
          f"fix ave/time rows: tallies {len(tallies)}, contacts {len(contacts)}, rolls "
          f"{len(rolls)}, expected {rows_expected + 1}, {rows_expected}, {rows_expected + 1}")
    growing = all(b[k] >= a[k] for a, b in zip(tallies, tallies[1:]) for k in (1, 2, 3, 4))
    check(growing and tallies[-1][1] > tallies[0][1], "cumulative work and losses only grow")
    touching = max(c[4] for c in contacts)
    force = min(c[5] for c in contacts)
    check(touching > 0 and force < 0, f"grains touch the lid (mean count up to {touching:.3g}, "
                                      f"mean force down to {force:.3g} N)")
    with open(os.path.join(out, "grains.dump")) as f:
        dump = f.read().split("ITEM: TIMESTEP")[1:]
    counts = [int(frame.split("ITEM: NUMBER OF ATOMS")[1].split()[0]) for frame in dump]
    check(len(counts) == round(duration / 0.2) + 1 and all(c == 661 for c in counts),
          f"dump: {len(counts)} frames of {set(counts)} grains")
    # The energy balance, with the lid's losses in the remainder too.
    first, last = rows[0], rows[-1]
    work = last["f_base[3]"]
    losses = last["f_base[4]"] + last["f_walls[1]"] + last["f_walls[2]"]
    check(work > losses > 0, f"base work {work:.4g} J > boundary losses {losses:.4g} J > 0 "
                             "(the rest: grain-grain and lid dissipation, and E_kin + E_pot)")


CASES = {"monolayer": monolayer, "showcase": showcase,
         "inner-wall-material": inner_wall_material, "granular-workflow": granular_workflow}


def main(argv: list[str]) -> int:
    if len(argv) != 3 or argv[0] not in CASES:
        print(f"usage: test_examples.py {{{','.join(CASES)}}} BUILD_DIR OUT_DIR", file=sys.stderr)
        return 2
    case, build, out = argv
    os.makedirs(out, exist_ok=True)
    check = Check()
    try:
        CASES[case](check, os.path.abspath(build), os.path.abspath(out))
    except (RuntimeError, OSError, annulus.InputError, KeyError, ValueError) as error:
        print(f"FAILED  {case}: {error}")
        return 1
    print(f"{case}: {len(check.failures)} failure(s)")
    return 1 if check.failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
