"""Tracer trajectories from LAMMPS: a text dump of the tracer grains (the
recipe of docs/annulus_pept.rst, "Tracers in LAMMPS") converted to the
package's tracer trajectory format (docs/annulus_edmd.rst, "Tracer
trajectories"), so that the PEPT tools read soft- and hard-sphere tracers
alike.

The dump must hold the columns id x y z (unscaled coordinates) and the
simulation time of each snapshot (``dump_modify ... time yes``), or the
timestep, with the timestep size given.
"""
from __future__ import annotations

import math
import os
from collections.abc import Iterator
from dataclasses import dataclass

from .fields import InputError
from .fields import read_text_lines
from .pept import finite_number, whole_number


@dataclass
class DumpFrame:
    time: float
    ids: list[int]
    positions: list[tuple[float, float, float]]


@dataclass
class Frame:
    """What the trajectory's header says of the scene (SI, lab frame)."""
    axis: tuple[float, float] = (0.0, 0.0)
    base: float = 0.0
    radii: tuple[float, float] = (0.0, 0.0)
    grains: int = 0
    diameter: float = 0.0


def read_dump(path: str, timestep: float | None = None) -> Iterator[DumpFrame]:
    """The frames of a LAMMPS text dump, in file order, atoms by ID."""
    lines = read_text_lines(path)
    k = 0

    def expect(prefix: str) -> str:
        nonlocal k
        if k >= len(lines) or not lines[k].startswith(prefix):
            got = lines[k] if k < len(lines) else "the end of the file"
            raise InputError(f"{path}:{k + 1}: expected '{prefix}' (got '{got}')")
        k += 1
        return lines[k - 1]

    while k < len(lines):
        if not lines[k].strip():
            k += 1
            continue
        time = math.nan
        if lines[k].startswith("ITEM: TIME"):
            expect("ITEM: TIME")
            time = finite_number(lines[k].strip(), f"{path}:{k + 1}: the time")
            k += 1
        expect("ITEM: TIMESTEP")
        step = whole_number(lines[k].strip(), f"{path}:{k + 1}", "the timestep", 0)
        k += 1
        if math.isnan(time):
            if timestep is None:
                raise InputError(f"{path}:{k}: the dump has no ITEM: TIME (dump_modify time yes); "
                                 "give the timestep size (--timestep)")
            time = step * timestep
        expect("ITEM: NUMBER OF ATOMS")
        count = whole_number(lines[k].strip(), f"{path}:{k + 1}", "the number of atoms", 1)
        k += 1
        expect("ITEM: BOX BOUNDS")
        k += 3
        columns = expect("ITEM: ATOMS").split()[2:]
        try:
            where = [columns.index(name) for name in ("id", "x", "y", "z")]
        except ValueError:
            raise InputError(f"{path}:{k}: the dump needs the columns id x y z "
                             f"(unscaled; got {' '.join(columns)})") from None
        rows = []
        for _ in range(count):
            if k >= len(lines):
                raise InputError(f"{path}:{k + 1}: the dump is truncated")
            words = lines[k].split()
            if len(words) != len(columns):
                raise InputError(f"{path}:{k + 1}: {len(words)} values, expected {len(columns)}")
            at = f"{path}:{k + 1}"
            rows.append((whole_number(words[where[0]], at, "the id", 1),
                         tuple(finite_number(words[w], f"{at}: a coordinate")
                               for w in where[1:])))
            k += 1
        rows.sort()
        yield DumpFrame(time, [r[0] for r in rows], [r[1] for r in rows])


def convert(dump: str, out: str, frame: Frame, *, length_unit: float = 1.0,
            time_unit: float = 1.0, timestep: float | None = None) -> int:
    """Writes the trajectory of `dump` to `out` (SI: lengths times
    length_unit, times times time_unit); returns the number of lines. The
    file is written whole or not at all."""
    frames = list(read_dump(dump, timestep))
    if len(frames) < 2:
        raise InputError(f"{dump}: needs at least two snapshots (got {len(frames)})")
    ids = frames[0].ids
    for i, f in enumerate(frames):
        if f.ids != ids:
            raise InputError(f"{dump}: snapshot {i + 1} holds atoms {f.ids}, the first {ids}: "
                             "dump one fixed group")
        if i and not f.time > frames[i - 1].time:
            raise InputError(f"{dump}: snapshot {i + 1} is not later than the one before "
                             f"({f.time} after {frames[i - 1].time})")
    interval = (frames[1].time - frames[0].time) * time_unit
    ri, ro = (r * length_unit for r in frame.radii)
    header = [
        "# annulus tracer trajectory 1",
        f"# source: LAMMPS dump {os.path.basename(dump)}",
        "# units: time s, length m",
        f"# frame: lab Cartesian; annulus axis x0 {frame.axis[0] * length_unit:.17g} "
        f"y0 {frame.axis[1] * length_unit:.17g}; base mean height "
        f"{frame.base * length_unit:.17g}; R_i {ri:.17g} R_o {ro:.17g}",
        f"# grains: count {frame.grains} diameter {frame.diameter * length_unit:.17g}",
        f"# tracers: {len(ids)} interval {interval:.17g}",
        "# columns: time id x y z",
    ]
    partial = out + ".part"
    with open(partial, "w") as f:
        f.write("\n".join(header) + "\n")
        for fr in frames:
            t = fr.time * time_unit
            for atom, (x, y, z) in zip(fr.ids, fr.positions):
                f.write(f"{t:.17g} {atom} {x * length_unit:.17g} {y * length_unit:.17g} "
                        f"{z * length_unit:.17g}\n")
    os.replace(partial, out)
    return len(frames) * len(ids)
