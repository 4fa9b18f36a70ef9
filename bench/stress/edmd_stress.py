#!/usr/bin/env python3
"""Benchmark (not a test): stress runs of the reference engine annulus-edmd.

Each case is the four-layer scene (examples/scenes/phase_map_four_layers.yaml:
2644 grains, sawtooth A = 0.302 sigma at 50 Hz, e = e_b = 0.91, walls 0.6)
with --set overrides: inelastic collapse with the TC model off and on,
restitutions of 0.1 and above 1 at the walls and the base, deep and
lid-pressed beds, initial states with overlapping or misplaced grains, and a
long run. For each it prints whether the run finished or stopped (and the
engine's message), the events, the events per CPU second, the simulated
time reached, the relative energy-balance residual and the largest overlap
(both from the log's end line), then the full messages.

    bench/stress/edmd_stress.py [build-dir] [--quick]

--quick shortens the long run (13 s, 1e7 events) to 1 s of simulated time.
"""
from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
from collections.abc import Callable
from typing import Any

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(REPO, "examples", "scenes", "phase_map_four_layers.yaml")
SIGMA = 0.005

# Every case: no field files, log rows every 0.1 s (seconds also work on a
# static base, where periods do not).
COMMON = ["run.averaging=0", "output.fields=none", "output.log_interval=0.1"]
STATIC = ["drive.amplitude=0"]


def cases(quick: bool) -> list[tuple[str, list[str], Callable[[str], list[str]] | None]]:
    """(name, overrides, preparation) triples; a preparation makes the data
    file a case starts from (and returns the extra overrides)."""
    out = []
    for e in (0.1, 0.3, 0.5):
        out.append((f"collapse: static base, e = {e}, TC off",
                    STATIC + [f"restitution.grain={e}", "tc=0", "run.equilibration=1"], None))
    for e in (0.1, 0.5):
        out.append((f"static base, e = {e}, TC on",
                    STATIC + [f"restitution.grain={e}", "run.equilibration=0.2"], None))
    for e in (0.3, 0.5):
        out.append((f"driven, e = {e}, TC off",
                    [f"restitution.grain={e}", "tc=0", "run.equilibration=1"], None))
    for e in (0.1, 1.2, 1.5):
        out.append((f"walls e_iw = e_ow = {e}",
                    [f"restitution.inner={e}", f"restitution.outer={e}", "run.equilibration=2"],
                    None))
    for e in (0.1, 1.2, 1.5):
        out.append((f"base e_b = {e}", [f"restitution.base={e}", "run.equilibration=2"], None))
    deep = ["grains.count=6610", "initial.height=[{sigma: 0.5}, {sigma: 60}]"]
    out.append(("deep bed, 10 layers, static base", deep + STATIC + ["run.equilibration=0.6"],
                None))
    out.append(("deep bed, 10 layers, driven", deep + ["run.equilibration=1"], None))
    for clearance in (0.7, 0.2, 0.05):
        out.append((f"lid {clearance} sigma above the settled bed, driven",
                    ["run.equilibration=1"], lambda d, c=clearance: lid_above_bed(d, c)))
    out.append(("initial state: two grains overlapping", ["run.equilibration=0.1"],
                lambda d: edited_bed(d, "overlap")))
    out.append(("initial state: a grain below the base", ["run.equilibration=0.1"],
                lambda d: edited_bed(d, "below")))
    long_run = "1" if quick else "13"
    out.append((f"long run, {long_run} s", [f"run.equilibration={long_run}"], None))
    return out


def run(program: str, overrides: list[str], directory: str) -> tuple[int, str, float]:
    """Runs the program; returns (status, stderr, CPU seconds)."""
    args = [program, SCENE, "-q", "-o", directory]
    for o in COMMON + overrides:
        args += ["--set", o]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(args, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode, p.stderr.strip(), cpu


# ------------------------------------------------------------ data files --

def settled_bed(program: str, directory: str) -> str:
    """The four layers settled on a static base for 0.5 s (TC on): the data
    file written at the end."""
    path = os.path.join(directory, "settled.data")
    if not os.path.exists(path):
        status, err, _ = run(program, STATIC + ["run.equilibration=0.5",
                                                 "output.data_file=settled.data"], directory)
        if status != 0:
            raise RuntimeError("settling run failed: " + err)
    return path


def read_atoms(path: str) -> tuple[list[str], list[int]]:
    """Lines of the data file and the indices of its Atoms lines."""
    with open(path) as f:
        lines = f.read().split("\n")
    start = lines.index("Atoms # sphere") + 2
    end = start
    while end < len(lines) and lines[end].strip():
        end += 1
    return lines, list(range(start, end))


def lid_above_bed(directory: str, clearance: float) -> list[str]:
    """A settled bed under a lid `clearance` sigma above its highest grain's
    top; the rising base (stroke 0.6 sigma) then presses the bed against it
    when the clearance is below the stroke."""
    path = settled_bed(PROGRAM, directory)
    lines, atoms = read_atoms(path)
    top = max(float(lines[i].split()[6]) for i in atoms) + 0.5 * SIGMA
    lid = top + clearance * SIGMA
    # Packing fraction between the base at the top of its stroke and the lid.
    area = 3.141592653589793 * ((14.5 * SIGMA) ** 2 - (3.5 * SIGMA) ** 2)
    volume = len(atoms) * 3.141592653589793 / 6 * SIGMA ** 3
    print(f"lid {clearance} sigma above the settled bed: packing fraction "
          f"{volume / (area * (lid - 0.302 * SIGMA)):.3f} at the top of the stroke",
          file=sys.stderr)
    return [f"initial={{data_file: {path}}}", f"domain.lid={lid!r}"]


def edited_bed(directory: str, what: str) -> list[str]:
    """The settled bed with atom 2 moved half a diameter from atom 1
    ("overlap") or atom 3 put 0.2 sigma into the base ("below")."""
    lines, atoms = read_atoms(settled_bed(PROGRAM, directory))
    words = [lines[i].split() for i in atoms[:3]]
    if what == "overlap":
        words[1][4:7] = [repr(float(words[0][4]) + 0.5 * SIGMA), words[0][5], words[0][6]]
    else:
        words[2][6] = repr(-0.2 * SIGMA)
    for k in range(3):
        lines[atoms[k]] = " ".join(words[k])
    path = os.path.join(directory, what + ".data")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return [f"initial={{data_file: {path}}}"]


# ------------------------------------------------------------------ logs --

def read_log(path: str) -> dict[str, Any]:
    """(time, events) of the last row, the end line's overlap and residual,
    the stop note (or None)."""
    result = {"time": None, "events": None, "overlap": None, "residual": None, "stopped": None}
    if not os.path.exists(path):
        return result
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("# stopped: "):
            result["stopped"] = line[len("# stopped: "):]
        elif line.startswith("# end: "):
            words = line.split()
            result["overlap"] = float(words[words.index("overlap") + 2])
            result["residual"] = float(words[-1])
        elif line and line[0] != "#" and not line.startswith("time[s]"):
            words = line.split()
            result["time"], result["events"] = float(words[0]), int(words[1])
    return result


def short(message: str) -> str:
    """The message's first clause, for the table."""
    for key in ("the clock has stalled", "faster than the speed limit", "rejects the initial state",
                "overlap", "not finite", "energy balance"):
        if key in message:
            if key == "the clock has stalled":
                hint = "collapse, TC off" if "inelastic collapse" in message else "TC on"
                return f"stalled ({hint})"
            if key == "faster than the speed limit":
                return "runaway speed"
            if key == "rejects the initial state":
                return "bad initial state"
            return key
    return message[:30]


def main() -> None:
    global PROGRAM
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    quick = "--quick" in sys.argv
    build = args[0] if args else os.path.join(REPO, "build")
    PROGRAM = os.path.join(build, "annulus-edmd")
    if not os.access(PROGRAM, os.X_OK):
        sys.exit(f"edmd_stress: no program {PROGRAM} (build the project first)")
    rows, notes = [], []
    with tempfile.TemporaryDirectory() as scratch:
        for k, (name, overrides, prepare) in enumerate(cases(quick)):
            directory = os.path.join(scratch, f"case{k}")
            os.makedirs(directory)
            extra = prepare(scratch) if prepare else []
            status, err, cpu = run(PROGRAM, overrides + extra, directory)
            log = read_log(os.path.join(directory, "log.edmd"))
            if status == 0:
                outcome = "finished"
            else:
                outcome = "stopped: " + short(err)
                notes.append(f"[{len(notes) + 1}] {name}: {err}")
                outcome += f" [{len(notes)}]"
            events = log["events"]
            rate = f"{events / cpu:.3g}" if events and cpu > 0 else "-"
            fmt = lambda v, f: f.format(v) if v is not None else "-"  # noqa: E731
            rows.append((name, outcome, fmt(events, "{:d}"), rate, fmt(log["time"], "{:.6g}"),
                         fmt(log["residual"], "{:.1e}"), fmt(log["overlap"], "{:.1e}")))
            print(" | ".join(rows[-1]), file=sys.stderr, flush=True)
    header = ("case", "result", "events", "events/s (CPU)", "t reached [s]",
              "energy residual", "max overlap [sigma]")
    widths = [max(len(r[c]) for r in rows + [header]) for c in range(len(header))]
    line = lambda r: "  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip()  # noqa: E731
    print(line(header))
    print("  ".join("-" * w for w in widths))
    for r in rows:
        print(line(r))
    print()
    for n in notes:
        print(n)


if __name__ == "__main__":
    main()
