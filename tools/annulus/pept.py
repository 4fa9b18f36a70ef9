"""Virtual PEPT (docs/annulus_pept.rst): the tracer trajectories of
annulus-edmd (format 1, output.tracers) or of a real positron emission
particle tracking experiment (plain columns t x y z), the location events a
PEPT detector would give of them (emulate), and the fields the PEPT method
measures from such events (analyse), written as a field-file set of format 2
that annulus.fields reads (write_fields).

    traj = pept.read_trajectory("tracers.txt")
    events = pept.emulate(traj, interval=1e-3, position_error=(2e-3,) * 3, seed=1)
    fields = pept.analyse(events)
    pept.write_fields(fields, "pept/fields.txt")

A Trajectory holds lengths in metres and times in seconds (read_trajectory
converts from the file's units); the options of read_trajectory and of
analyse that are lengths (axis, base, radii, diameter, the grid) are in the
file's own length unit, and kept as its `length_unit` (metres per unit).
The estimators, with their formulas and error bars, are those of
docs/annulus_pept.rst. tools/annulus-pept runs main(). numpy is imported
where it is used, so that the tool can report its absence.
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from .fields import SUPPORTED_FORMAT, FieldFile, InputError, read_text_lines

if TYPE_CHECKING:
    import numpy as np

PROG = "annulus-pept"
TRAJECTORY_FORMAT = 1
FIRST_LINE = f"# annulus tracer trajectory {TRAJECTORY_FORMAT}"
# Metres and seconds per unit of the names a file or an option may give.
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6}
TIME_UNITS = {"s": 1.0, "ms": 1e-3, "us": 1e-6}

# The header lines of format 1, in their order: key, start, pattern, and
# the layout that a message quotes.
TRAJECTORY_HEADER = (
    ("source", "# source:", r"# source:(?P<source>.*)", "# source: TEXT"),
    ("units", "# units:", r"# units: time (?P<time>\S+), length (?P<length>\S+)",
     "# units: time s, length m"),
    ("frame", "# frame:", r"# frame: lab Cartesian; annulus axis x0 (?P<x0>\S+) y0 (?P<y0>\S+); "
     r"base mean height (?P<base>\S+); R_i (?P<r_i>\S+) R_o (?P<r_o>\S+)",
     "# frame: lab Cartesian; annulus axis x0 X y0 Y; base mean height Z; R_i R R_o R"),
    ("grains", "# grains:", r"# grains: count (?P<count>\S+) diameter (?P<diameter>\S+)",
     "# grains: count N diameter D"),
    ("tracers", "# tracers:", r"# tracers: (?P<tracers>\S+) interval (?P<interval>\S+)",
     "# tracers: N interval T"),
    ("columns", "# columns:", r"# columns: time id x y z", "# columns: time id x y z"),
)
HEADER_ORDER = [key for key, *_ in TRAJECTORY_HEADER]


# --------------------------------------------------------------------------
# Trajectories
# --------------------------------------------------------------------------

@dataclass
class Trajectory:
    """Tracer positions in the lab frame: time (n,) in s, ids (n,), position
    (n, 3) in m, in time order (lines of one time in id order); the annulus
    axis (x0, y0) and the base's mean height in m; radii (R_i, R_o) in m
    (R_i 0 without an inner wall), the grain count and diameter (m) and the
    sampling interval (s) when known; the file's units (metres and seconds
    per unit) for the options given in them."""
    time: np.ndarray
    ids: np.ndarray
    position: np.ndarray
    axis: tuple[float, float] = (0.0, 0.0)
    base: float = 0.0
    radii: tuple[float, float] | None = None
    grains: int | None = None
    diameter: float | None = None
    interval: float | None = None
    source: str = ""
    path: str = ""
    length_unit: float = 1.0
    time_unit: float = 1.0

    def tracers(self) -> list[tuple[int, np.ndarray]]:
        """(id, indices in time order) of each tracer, by id."""
        import numpy as np
        order = np.argsort(self.ids, kind="stable")
        ids = self.ids[order]
        starts = np.flatnonzero(np.r_[True, ids[1:] != ids[:-1]])
        ends = np.r_[starts[1:], len(ids)]
        return [(int(ids[a]), order[a:b]) for a, b in zip(starts, ends)]


def finite_number(text: str, where: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{where}: '{text}' is not a number") from None
    if not math.isfinite(value):
        raise InputError(f"{where}: '{text}' is not a finite number")
    return value


def whole_number(text: str, where: str, what: str, least: int) -> int:
    if not re.fullmatch(r"[+]?\d+", text) or int(text) < least:
        raise InputError(f"{where}: {what} '{text}' is not a whole number >= {least}")
    return int(text)


def unit_factors(units: str | Sequence[str] | None, where: str) -> tuple[float, float]:
    """Metres and seconds per unit of 'LENGTH,TIME' (e.g. 'mm,ms'); None: m, s."""
    if units is None:
        return 1.0, 1.0
    names = units.split(",") if isinstance(units, str) else list(units)
    if len(names) != 2 or names[0].strip() not in LENGTH_UNITS \
            or names[1].strip() not in TIME_UNITS:
        raise InputError(f"{where}: units '{units}' are not LENGTH,TIME with LENGTH one of "
                         f"{', '.join(LENGTH_UNITS)} and TIME one of {', '.join(TIME_UNITS)}")
    return LENGTH_UNITS[names[0].strip()], TIME_UNITS[names[1].strip()]


def parse_header_line(key: str, line: str, where: str) -> dict[str, Any]:
    """The values of a format-1 header line, checked."""
    _, start, pattern, layout = TRAJECTORY_HEADER[HEADER_ORDER.index(key)]
    found = re.fullmatch(pattern + r"\s*", line)
    if not found:
        raise InputError(f"{where}: malformed '{start}' line (expected '{layout}'): "
                         f"{line.strip()}")
    v = found.groupdict()
    if key == "source":
        return {"source": v["source"].strip()}
    if key == "units":
        if v["time"] not in TIME_UNITS or v["length"] not in LENGTH_UNITS:
            raise InputError(f"{where}: unknown units 'time {v['time']}, length {v['length']}' "
                             f"(time: {', '.join(TIME_UNITS)}; length: {', '.join(LENGTH_UNITS)})")
        return {"time_unit": TIME_UNITS[v["time"]], "length_unit": LENGTH_UNITS[v["length"]]}
    if key == "frame":
        x0, y0, base, r_i, r_o = (finite_number(v[k], where) for k in
                                  ("x0", "y0", "base", "r_i", "r_o"))
        if not 0.0 <= r_i < r_o:
            raise InputError(f"{where}: impossible radii R_i {r_i:g} R_o {r_o:g} "
                             "(need 0 <= R_i < R_o)")
        return {"axis": (x0, y0), "base": base, "radii": (r_i, r_o)}
    if key == "grains":
        diameter = finite_number(v["diameter"], where)
        if diameter <= 0.0:
            raise InputError(f"{where}: diameter {diameter:g} must be > 0")
        return {"grains": whole_number(v["count"], where, "count", 1), "diameter": diameter}
    if key == "tracers":
        interval = finite_number(v["interval"], where)
        if interval <= 0.0:
            raise InputError(f"{where}: interval {interval:g} must be > 0")
        return {"tracers": whole_number(v["tracers"], where, "tracer count", 1),
                "interval": interval}
    return {}


def read_format_header(lines: list[str], path: str) -> tuple[dict[str, Any], int]:
    """The header of a format-1 file (its values by name, lengths and times in
    the file's units) and the index of its first data line."""
    found = re.fullmatch(r"# annulus tracer trajectory (\S+)\s*", lines[0])
    if not found or found.group(1) != str(TRAJECTORY_FORMAT):
        raise InputError(f"{path}:1: trajectory format "
                         f"'{found.group(1) if found else lines[0]}' is not supported "
                         f"(only '{FIRST_LINE}')")
    values: dict[str, Any] = {}
    seen: list[str] = []
    i = 1
    while i < len(lines) and (not lines[i].strip() or lines[i].startswith("#")):
        where, line = f"{path}:{i + 1}", lines[i]
        key = next((k for k, start, *_ in TRAJECTORY_HEADER if line.startswith(start)), None)
        i += 1
        if key is None:
            continue    # other comments are notes
        if key in seen:
            raise InputError(f"{where}: a second '{line.split(':')[0]}:' line")
        if seen and HEADER_ORDER.index(key) < HEADER_ORDER.index(seen[-1]):
            raise InputError(f"{where}: '{key}' after '{seen[-1]}': the header lines come in "
                             f"the order {', '.join(HEADER_ORDER)}")
        values.update(parse_header_line(key, line, where))
        seen.append(key)
        if key == "columns":
            break
    for key, start, *_ in TRAJECTORY_HEADER:
        if key not in seen:
            raise InputError(f"{path}: no '{start}' header line (before the data)")
    return values, i


def data_rows(lines: list[str], first: int, names: Sequence[str],
              path: str) -> tuple[np.ndarray, np.ndarray]:
    """The numbers of the data lines from index first on (blank and '#' lines
    skipped) as an (n, len(names)) array, and their line numbers."""
    import numpy as np
    rows, numbers = [], []
    for i in range(first, len(lines)):
        text = lines[i]
        if not text.strip() or text.lstrip().startswith("#"):
            continue
        words = text.split()
        if len(words) != len(names):
            raise InputError(f"{path}:{i + 1}: {len(words)} values, expected {len(names)} "
                             f"({' '.join(names)})")
        rows.append(words)
        numbers.append(i + 1)
    if not rows:
        raise InputError(f"{path}: no data lines")
    try:
        table = np.array(rows, dtype=float)
    except ValueError:
        table = None
    if table is None or not np.all(np.isfinite(table)):
        # The first bad value, named with its line.
        table = np.array([[finite_number(word, f"{path}:{number}") for word in words]
                          for words, number in zip(rows, numbers)])
    return table, np.array(numbers)


def check_times(time: np.ndarray, ids: np.ndarray, lines: np.ndarray, path: str) -> None:
    """Times must increase; lines of one time (a sample) must be in id order."""
    import numpy as np
    step = np.diff(time)
    bad = (step < 0) | ((step == 0) & (np.diff(ids) <= 0))
    if bad.any():
        k = int(np.argmax(bad)) + 1
        why = ("the same time and id as the line before, or an id out of order"
               if step[k - 1] == 0 else f"after {time[k - 1]!r}")
        raise InputError(f"{path}:{lines[k]}: time {time[k]!r} {why}: times must increase "
                         "(lines of one sample time in id order)")


def read_trajectory(path: str, units: str | Sequence[str] | None = None,
                    axis: Sequence[float] | None = None, base: float | None = None,
                    radii: Sequence[float] | None = None, grains: int | None = None,
                    diameter: float | None = None) -> Trajectory:
    """Reads a tracer trajectory: format 1 (docs/annulus_pept.rst), or plain
    columns 't x y z' of a real PEPT file (comment lines '#' skipped). units
    ('LENGTH,TIME', e.g. 'mm,ms'; default m,s) are those of a plain file; a
    format-1 file's header gives its own (units, if given, must agree). axis
    (x0, y0), base, radii (R_i, R_o), grains and diameter, in the file's
    length unit, replace the header's values. InputError names the file and
    the line of a problem."""
    import numpy as np
    lines = read_text_lines(path)
    if not lines:
        raise InputError(f"{path}: empty file")
    length_unit, time_unit = unit_factors(units, path)
    header: dict[str, Any] = {}
    if lines[0].startswith("# annulus tracer trajectory"):
        header, first = read_format_header(lines, path)
        if units is not None and (header["length_unit"], header["time_unit"]) != \
                (length_unit, time_unit):
            raise InputError(f"{path}: units '{units}' given, but its '# units:' line says "
                             "otherwise")
        length_unit, time_unit = header["length_unit"], header["time_unit"]
        table, numbers = data_rows(lines, first, ("time", "id", "x", "y", "z"), path)
        ids, xyz = table[:, 1], table[:, 2:5]
        bad = (ids != np.floor(ids)) | (ids < 0) | (ids >= header["grains"])
        if bad.any():
            k = int(np.argmax(bad))
            raise InputError(f"{path}:{numbers[k]}: id {ids[k]:g} is not a grain index 0 to "
                             f"{header['grains'] - 1}")
        ids = ids.astype(np.int64)
        distinct = np.unique(ids, return_index=True)[1]
        if len(distinct) > header["tracers"]:
            k = int(np.sort(distinct)[header["tracers"]])
            raise InputError(f"{path}:{numbers[k]}: id {ids[k]} is one more tracer than the "
                             f"{header['tracers']} of the '# tracers:' line")
    else:
        table, numbers = data_rows(lines, 0, ("t", "x", "y", "z"), path)
        ids, xyz = np.zeros(len(table), dtype=np.int64), table[:, 1:4]
    time = table[:, 0]
    check_times(time, ids, numbers, path)
    return make_trajectory(time, ids, xyz, header, path, length_unit, time_unit,
                           axis, base, radii, grains, diameter)


def make_trajectory(time: np.ndarray, ids: np.ndarray, xyz: np.ndarray, header: dict[str, Any],
                    path: str, length_unit: float, time_unit: float,
                    axis: Sequence[float] | None, base: float | None,
                    radii: Sequence[float] | None, grains: int | None,
                    diameter: float | None) -> Trajectory:
    """A Trajectory in m and s from the file's values and the options that
    replace them (in the file's units)."""
    pick = lambda option, key: header.get(key) if option is None else option
    axis, base, radii = pick(axis, "axis") or (0.0, 0.0), pick(base, "base"), pick(radii, "radii")
    grains, diameter = pick(grains, "grains"), pick(diameter, "diameter")
    if radii is not None and not (len(radii) == 2 and 0.0 <= radii[0] < radii[1]):
        raise InputError(f"{path}: radii {tuple(radii)} are not 0 <= R_i < R_o")
    if grains is not None and grains < 1:
        raise InputError(f"{path}: grain count {grains} must be >= 1")
    if diameter is not None and not diameter > 0.0:
        raise InputError(f"{path}: diameter {diameter} must be > 0")
    interval = header.get("interval")
    return Trajectory(
        time=time * time_unit, ids=ids, position=xyz * length_unit,
        axis=(float(axis[0]) * length_unit, float(axis[1]) * length_unit),
        base=(0.0 if base is None else float(base)) * length_unit,
        radii=None if radii is None else (radii[0] * length_unit, radii[1] * length_unit),
        grains=grains, diameter=None if diameter is None else diameter * length_unit,
        interval=None if interval is None else interval * time_unit,
        source=header.get("source", "PEPT file (plain columns t x y z)"), path=path,
        length_unit=length_unit, time_unit=time_unit)


def write_atomically(path: str, write: Callable[[Any], None]) -> None:
    """Writes path through a temporary beside it: a failure leaves the old file."""
    temporary = path + ".tmp"
    try:
        with open(temporary, "w", encoding="utf-8") as handle:
            write(handle)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def write_trajectory(trajectory: Trajectory, path: str) -> None:
    """Writes format 1 in m and s, numbers with 17 significant digits.
    InputError when the trajectory lacks what the header needs (radii,
    grain count and diameter, interval)."""
    import numpy as np
    t = trajectory
    missing = [name for name, value in (("radii", t.radii), ("grain count", t.grains),
                                        ("diameter", t.diameter), ("interval", t.interval))
               if value is None]
    if missing:
        raise InputError(f"{t.path or 'trajectory'}: no {', '.join(missing)} for the header "
                         "of a format-1 file (give them as options)")
    if not t.interval > 0.0:
        raise InputError(f"{t.path or 'trajectory'}: interval {t.interval!r} must be > 0")
    header = [FIRST_LINE, f"# source: {t.source}", "# units: time s, length m",
              f"# frame: lab Cartesian; annulus axis x0 {t.axis[0]!r} y0 {t.axis[1]!r}; "
              f"base mean height {t.base!r}; R_i {t.radii[0]!r} R_o {t.radii[1]!r}",
              f"# grains: count {t.grains} diameter {t.diameter!r}",
              f"# tracers: {len(np.unique(t.ids))} interval {t.interval!r}",
              "# columns: time id x y z"]
    table = np.column_stack([t.time, t.ids, t.position])

    def write(handle: Any) -> None:
        handle.write("\n".join(header) + "\n")
        np.savetxt(handle, table, fmt=["%.17g", "%d", "%.17g", "%.17g", "%.17g"])
    write_atomically(path, write)


# --------------------------------------------------------------------------
# The detector: location events
# --------------------------------------------------------------------------

def event_times(t_lo: float, t_hi: float, anchor: float, interval: float, random: bool,
                rng: np.random.Generator) -> np.ndarray:
    """Location times in [t_lo, t_hi]: anchor + k interval, or a Poisson
    process of rate 1/interval from t_lo (exponential gaps)."""
    import numpy as np
    if t_hi < t_lo:
        return np.zeros(0)
    if not random:
        first = math.ceil((t_lo - anchor) / interval - 1e-9)
        last = math.floor((t_hi - anchor) / interval + 1e-9)
        return anchor + np.arange(first, last + 1) * interval
    expected = (t_hi - t_lo) / interval
    gaps = rng.exponential(interval, size=int(expected + 6.0 * math.sqrt(expected) + 10))
    times = t_lo + np.cumsum(gaps)
    while times[-1] <= t_hi:    # rare: more events than the draw covered
        more = t_lo + np.cumsum(rng.exponential(interval, size=len(gaps)))
        times = np.concatenate([times, more - t_lo + times[-1]])
    return times[times <= t_hi]


def interpolate(t: np.ndarray, x: np.ndarray, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Positions at times, linear between the samples (t, x); a time within
    1e-6 of its sample interval from a sample takes that sample's time and
    position exactly (an event on a sample, up to the rounding of the times)."""
    import numpy as np
    n = len(t)
    k = np.clip(np.searchsorted(t, times, side="right") - 1, 0, n - 2)
    u = (times - t[k]) / (t[k + 1] - t[k])
    at_next = u >= 1.0 - 1e-6
    k = np.where(at_next, k + 1, k)
    u = np.where(at_next | (u <= 1e-6), 0.0, u)
    times = np.where(u == 0.0, t[k], times)
    after = np.minimum(k + 1, n - 1)
    return times, x[k] + u[:, None] * (x[after] - x[k])


def window_means(t: np.ndarray, x: np.ndarray, times: np.ndarray, width: float) -> np.ndarray:
    """Means of the piecewise-linear path (t, x) over [time - width/2, time +
    width/2]: its exact integral (the cumulative one, quadratic in each
    interval) over the window, divided by width."""
    import numpy as np
    origin = x[0].copy()
    x = x - origin    # a small integral keeps its precision
    step = np.diff(t)
    knots = np.vstack([np.zeros((1, 3)), np.cumsum(0.5 * (x[1:] + x[:-1]) * step[:, None], 0)])

    def integral(at: np.ndarray) -> np.ndarray:
        k = np.clip(np.searchsorted(t, at, side="right") - 1, 0, len(t) - 2)
        u = (at - t[k])[:, None]
        slope = (x[k + 1] - x[k]) / step[k][:, None]
        return knots[k] + x[k] * u + 0.5 * slope * u ** 2

    return origin + (integral(times + 0.5 * width) - integral(times - 0.5 * width)) / width


def error_triple(error: float | Sequence[float], what: str) -> tuple[float, float, float]:
    """(sx, sy, sz) from one value or three, each finite and >= 0."""
    values = [float(error)] * 3 if isinstance(error, (int, float)) else [float(e) for e in error]
    if len(values) == 1:
        values *= 3
    if len(values) != 3 or not all(math.isfinite(v) and v >= 0.0 for v in values):
        raise ValueError(f"{what} must be one or three finite values >= 0, not {error!r}")
    return values[0], values[1], values[2]


def emulate_tracer(t: np.ndarray, x: np.ndarray, interval: float, random: bool,
                   smearing: float, max_gap: float,
                   rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """One tracer's event times and exact (or window-mean) positions, within
    each stretch of its record without a gap over max_gap median gaps (no
    event is made up where the trajectory has no samples)."""
    import numpy as np
    step = np.diff(t)
    cuts = np.flatnonzero(step > max_gap * np.median(step)) + 1
    times, positions = [], []
    for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(t)]):
        if b - a < 2:
            continue
        ts, xs = t[a:b], x[a:b]
        te = event_times(ts[0] + 0.5 * smearing, ts[-1] - 0.5 * smearing, t[0], interval,
                         random, rng)
        if smearing > 0.0:
            xe = window_means(ts, xs, te, smearing)
        else:
            te, xe = interpolate(ts, xs, te)
        times.append(te)
        positions.append(xe)
    if not times:
        return np.zeros(0), np.zeros((0, 3))
    return np.concatenate(times), np.concatenate(positions)


def emulate(trajectory: Trajectory, interval: float, random: bool = False,
            position_error: float | Sequence[float] = 0.0, smearing: float = 0.0,
            seed: int | None = 1, max_gap: float = 20.0) -> Trajectory:
    """The location events of a PEPT detector of the exact trajectory: one
    every interval (s; random: exponential gaps of that mean, a Poisson
    process), positions interpolated linearly between the trajectory's
    samples (an event on a sample takes it exactly), averaged over a window
    of smearing seconds about the event's time when smearing > 0, with an
    independent Gaussian error of standard deviation position_error (m;
    one value or (sx, sy, sz)) per axis. Events lie within each tracer's
    record (smearing / 2 inside it) and not in its gaps over max_gap median
    gaps. Seeded: the same seed and settings give the same events (numpy
    Generator, PCG64). ValueError for bad settings; InputError when no
    event results."""
    import numpy as np
    if not (math.isfinite(interval) and interval > 0.0):
        raise ValueError(f"interval must be > 0, not {interval!r}")
    if not (math.isfinite(smearing) and smearing >= 0.0):
        raise ValueError(f"smearing must be >= 0, not {smearing!r}")
    errors = np.array(error_triple(position_error, "position_error"))
    rng = np.random.default_rng(seed)
    pieces = []
    for tracer, index in trajectory.tracers():
        if len(index) < 2:
            continue
        times, positions = emulate_tracer(trajectory.time[index], trajectory.position[index],
                                          interval, random, smearing, max_gap, rng)
        positions = positions + rng.standard_normal(positions.shape) * errors
        pieces.append((times, np.full(len(times), tracer, dtype=np.int64), positions))
    time = np.concatenate([p[0] for p in pieces]) if pieces else np.zeros(0)
    if len(time) == 0:
        raise InputError(f"{trajectory.path}: no location event: no tracer has two samples "
                         f"{smearing:g} s apart or more")
    ids = np.concatenate([p[1] for p in pieces])
    position = np.concatenate([p[2] for p in pieces])
    order = np.lexsort((ids, time))
    kind = "random (exponential gaps)" if random else "regular"
    source = (f"annulus-pept emulate: interval {interval:.10g} s {kind}, position_error "
              f"{errors[0]:.6g} {errors[1]:.6g} {errors[2]:.6g} m, smearing {smearing:.6g} s, "
              f"seed {seed}; of {os.path.basename(trajectory.path) or 'a trajectory'} "
              f"(source: {trajectory.source})")
    return replace(trajectory, time=time[order], ids=ids[order], position=position[order],
                   interval=float(interval), source=source)


# --------------------------------------------------------------------------
# The analysis: grid, settings, events
# --------------------------------------------------------------------------

@dataclass
class Grid:
    """The (r, z) grid of the fields, in m: nr x nz rings (the whole azimuth)
    from r_lo to r_hi and z_lo to z_hi (lab heights), about the axis (x0, y0).
    Bins are numbered iz * nr + ir, the rows of the field file."""
    nr: int
    nz: int
    r_lo: float
    r_hi: float
    z_lo: float
    z_hi: float
    axis: tuple[float, float] = (0.0, 0.0)

    @property
    def dr(self) -> float:
        return (self.r_hi - self.r_lo) / self.nr

    @property
    def dz(self) -> float:
        return (self.z_hi - self.z_lo) / self.nz

    @property
    def nbins(self) -> int:
        return self.nr * self.nz

    def r_edges(self) -> np.ndarray:
        import numpy as np
        return self.r_lo + self.dr * np.arange(self.nr + 1)

    def z_centres(self) -> np.ndarray:
        import numpy as np
        return self.z_lo + self.dz * (np.arange(self.nz) + 0.5)

    def r_centres(self) -> np.ndarray:
        import numpy as np
        return self.r_lo + self.dr * (np.arange(self.nr) + 0.5)

    def ring_areas(self) -> np.ndarray:
        """pi (r2^2 - r1^2) of each radial bin."""
        import numpy as np
        edges = self.r_edges()
        return np.pi * (edges[1:] ** 2 - edges[:-1] ** 2)

    def volumes(self) -> np.ndarray:
        """The annular volume pi (r2^2 - r1^2) dz of every bin (flat)."""
        import numpy as np
        return np.tile(self.ring_areas() * self.dz, self.nz)

    def locate(self, r: np.ndarray, z: np.ndarray) -> np.ndarray:
        """The bin of each (r, z), -1 outside the grid."""
        import numpy as np
        ir = np.floor((r - self.r_lo) / self.dr)
        iz = np.floor((z - self.z_lo) / self.dz)
        inside = (ir >= 0) & (ir < self.nr) & (iz >= 0) & (iz < self.nz)
        return np.where(inside, iz * self.nr + ir, -1).astype(np.int64)


def regular_grid(lo: float, hi: float, step: float, what: str) -> int:
    """The number of bins of width step from lo to hi (it must divide)."""
    if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
        raise ValueError(f"the {what} range {lo:g} to {hi:g} is empty")
    if not (math.isfinite(step) and step > 0.0):
        raise ValueError(f"the {what} bin width must be > 0, not {step!r}")
    n = round((hi - lo) / step)
    if n < 1 or abs(n * step - (hi - lo)) > 1e-6 * step:
        raise ValueError(f"the {what} bin width {step:g} does not divide the range "
                         f"{lo:g} to {hi:g}")
    return n


@dataclass
class Settings:
    """What analyse does, in m, s and kg: the grid, the grains (count,
    diameter, mass), gravity, reduced output, the band (lab heights), the
    velocity window and the MSD lags (in location events), the blocks, the
    reliability threshold (location events in a bin), the gap that ends a
    segment (times the median gap), the position error (None: fitted by the
    MSD intercept) and the MSD model ('quadratic' or 'cubic')."""
    grid: Grid
    grains: int
    diameter: float
    mass: float
    gravity: float
    reduced: bool
    band: tuple[float, float]
    window: int = 20
    lags: int = 10
    blocks: int = 10
    min_weight: float = 100.0
    max_gap: float = 20.0
    error: tuple[float, float, float] | None = None
    model: str = "quadratic"

    def powers(self) -> tuple[int, ...]:
        """The powers of the lag in the MSD model (0: the intercept 2 s^2)."""
        return ((2,) if self.error is not None else (0, 2)) + \
            ((3,) if self.model == "cubic" else ())


def like_settings(like: str) -> dict[str, Any]:
    """The grid (m), units and band (m) of an existing field file, so that
    the fields can be compared bin by bin (its box units taken as SI)."""
    meta = FieldFile(like, []).meta
    g, grains, units = meta["grid"], meta["grains"], meta["units"]
    out = {"grid": Grid(g["nr"], g["nz"], g["r_lo"], g["r_hi"], g["z_lo"], g["z_hi"]),
           "reduced": units["reduced"], "diameter": grains["diameter"], "mass": grains["mass"]}
    if units["reduced"]:
        out.update(diameter=units["sigma"], mass=units["mass"], gravity=units["gravity"])
    if os.path.exists(like + ".r"):
        lo, hi = FieldFile(like + ".r", []).meta["band"]
        scale = units["sigma"] if units["reduced"] else 1.0
        out["band"] = (lo * scale, hi * scale)
    return out


def grid_of_options(trajectory: Trajectory, diameter: float, r_range: Sequence[float] | None,
                    z_range: Sequence[float] | None, dr: float | None, dz: float | None,
                    sigma_units: bool) -> Grid:
    """The grid from the options (in the file's length unit, or in grain
    diameters with sigma_units); defaults: R_i to R_o, the base to 10 sigma
    above it, bins of sigma / 2."""
    unit = diameter if sigma_units else trajectory.length_unit
    if r_range is None:
        if trajectory.radii is None:
            raise ValueError("no radii R_i, R_o known: give the radial range of the grid "
                             "(or the radii)")
        r_lo, r_hi = trajectory.radii
    else:
        r_lo, r_hi = (float(v) * unit for v in r_range)
    if z_range is None:
        z_lo, z_hi = trajectory.base, trajectory.base + 10.0 * diameter
    else:
        z_lo, z_hi = (float(v) * unit for v in z_range)
    step_r = 0.5 * diameter if dr is None else dr * unit
    step_z = 0.5 * diameter if dz is None else dz * unit
    if r_lo < 0.0:
        raise ValueError(f"the radial range starts below 0 ({r_lo:g} m)")
    return Grid(regular_grid(r_lo, r_hi, step_r, "radial"),
                regular_grid(z_lo, z_hi, step_z, "height"), r_lo, r_hi, z_lo, z_hi,
                trajectory.axis)


def analysis_settings(trajectory: Trajectory, options: dict[str, Any]) -> Settings:
    """Settings from analyse's keyword options (see analyse); ValueError for
    a bad or missing one."""
    o = dict(options)
    unit = trajectory.length_unit
    known = like_settings(o["like"]) if o.get("like") else {}
    if known and any(o.get(k) is not None for k in ("r_range", "z_range", "dr", "dz")):
        raise ValueError("give either like (the grid of a field file) or the grid options")
    grains = o.get("grains") if o.get("grains") is not None else trajectory.grains
    if grains is None or int(grains) != grains or grains < 1:
        raise ValueError(f"the number of grains is unknown or not >= 1 ({grains!r}): give it")
    diameter = o["diameter"] * unit if o.get("diameter") is not None else \
        known.get("diameter", trajectory.diameter)
    if diameter is None or not diameter > 0.0:
        raise ValueError("the grain diameter is unknown: give it")
    if known and abs(diameter - known["diameter"]) > 1e-9 * diameter:
        raise ValueError(f"the diameter {diameter:g} m differs from the {known['diameter']:g} m "
                         f"of {o['like']}")
    if known and any(o.get(k) is not None for k in ("mass", "density", "gravity", "reduced")):
        raise ValueError("give either like (the units of a field file) or mass, density, "
                         "gravity and the units")
    density = o.get("density") or 2500.0
    mass = o.get("mass") or known.get("mass") or density * math.pi * diameter ** 3 / 6.0
    gravity = known.get("gravity", o.get("gravity") or 9.81)
    grid = known["grid"] if known else grid_of_options(
        trajectory, diameter, o.get("r_range"), o.get("z_range"), o.get("dr"), o.get("dz"),
        bool(o.get("sigma_units")))
    grid = replace(grid, axis=trajectory.axis)
    if o.get("band") is None and "band" in known:
        band = known["band"]
    else:
        lo, hi = o.get("band") or (2.5, 5.0)
        band = (trajectory.base + lo * diameter, trajectory.base + hi * diameter)
    error = o.get("error", "fit")
    if isinstance(error, str):
        if error != "fit":
            raise ValueError(f"error must be 'fit' or (sx, sy, sz), not {error!r}")
        error = None
    else:
        error = tuple(e * unit for e in error_triple(error, "error"))
    s = Settings(grid=grid, grains=int(grains), diameter=diameter, mass=mass, gravity=gravity,
                 reduced=known.get("reduced", o.get("reduced") is not False), band=band,
                 window=o.get("window", 20), lags=o.get("lags", 10), blocks=o.get("blocks", 10),
                 min_weight=o.get("min_weight", 100.0), max_gap=o.get("max_gap", 20.0),
                 error=error, model=o.get("model", "quadratic"))
    check_settings(s)
    return s


def check_settings(s: Settings) -> None:
    if s.model not in ("quadratic", "cubic"):
        raise ValueError(f"model must be 'quadratic' or 'cubic', not {s.model!r}")
    if int(s.window) != s.window or s.window < 2:
        raise ValueError(f"window must be a whole number >= 2 of location events, not {s.window}")
    fewest = len(s.powers())
    if int(s.lags) != s.lags or s.lags < fewest:
        raise ValueError(f"lags must be a whole number >= {fewest} for this MSD model "
                         f"(one per fitted term), not {s.lags}")
    if int(s.blocks) != s.blocks or s.blocks < 1:
        raise ValueError(f"blocks must be a whole number >= 1, not {s.blocks}")
    if not (s.min_weight >= 0.0 and s.max_gap > 1.0 and s.mass > 0.0 and s.gravity > 0.0):
        raise ValueError("min_weight must be >= 0, max_gap > 1, mass and gravity > 0")
    if not s.band[1] > s.band[0]:
        raise ValueError(f"the band {s.band[0]:g} to {s.band[1]:g} m is empty")


@dataclass
class Events:
    """The location events as segments of continuous tracking, one after the
    other: time (n,), position (n, 3), segment (n,); tau_ref: the median gap
    between consecutive events of a segment (the unit of the MSD fit's lags)."""
    time: np.ndarray
    position: np.ndarray
    segment: np.ndarray
    tau_ref: float
    segments: int


def tracked_segments(trajectory: Trajectory, max_gap: float) -> Events:
    """Each tracer's events, split where a gap exceeds max_gap times the
    tracer's median gap (the tracer was not located: no displacement, window
    or occupancy spans it)."""
    import numpy as np
    times, positions, labels, gaps = [], [], [], []
    count = 0
    for _, index in trajectory.tracers():
        t = trajectory.time[index]
        step = np.diff(t)
        cut = step > max_gap * np.median(step) if len(step) else np.zeros(0, dtype=bool)
        labels.append(count + np.concatenate([[0], np.cumsum(cut)]))
        count = int(labels[-1][-1]) + 1
        times.append(t)
        positions.append(trajectory.position[index])
        gaps.append(step[~cut])
    within = np.concatenate(gaps)
    if len(within) == 0:
        raise InputError(f"{trajectory.path}: fewer than two location events of one tracer")
    return Events(np.concatenate(times), np.concatenate(positions), np.concatenate(labels),
                  float(np.median(within)), count)


@dataclass
class Clock:
    """The blocks of equal time from start to start + duration."""
    start: float
    duration: float
    blocks: int

    def block(self, t: np.ndarray) -> np.ndarray:
        import numpy as np
        k = np.floor((t - self.start) / (self.duration / self.blocks))
        return np.clip(k, 0, self.blocks - 1).astype(np.int64)


def cylindrical(position: np.ndarray, axis: tuple[float, float]) -> tuple[np.ndarray, ...]:
    """r, cos(phi), sin(phi) about the axis (phi = 0 on the axis itself)."""
    import numpy as np
    dx, dy = position[:, 0] - axis[0], position[:, 1] - axis[1]
    r = np.hypot(dx, dy)
    safe = np.where(r > 0.0, r, 1.0)
    return r, np.where(r > 0.0, dx / safe, 1.0), np.where(r > 0.0, dy / safe, 0.0)


def binned(keys: np.ndarray, values: np.ndarray | None, size: int) -> np.ndarray:
    import numpy as np
    return np.bincount(keys, weights=values, minlength=size).astype(float)


# --------------------------------------------------------------------------
# The analysis: sums per block and bin
# --------------------------------------------------------------------------

def occupancy_sums(events: Events, s: Settings, clock: Clock) -> dict[str, np.ndarray]:
    """Time in each bin per block: every event weighs half the gaps to its
    neighbours in its segment (the time it stands for), so that a location
    rate that varies over the detector does not bias the occupancy. Also the
    events per block and bin, and each block's tracked time (all events)."""
    import numpy as np
    t = events.time
    same = events.segment[1:] == events.segment[:-1]
    half = 0.5 * np.where(same, np.diff(t), 0.0)
    weight = np.concatenate([half, [0.0]]) + np.concatenate([[0.0], half])
    block = clock.block(t)
    r, _, _ = cylindrical(events.position, s.grid.axis)
    b = s.grid.locate(r, events.position[:, 2])
    size = clock.blocks * s.grid.nbins
    key = block * s.grid.nbins + b
    inside = b >= 0
    shape = (clock.blocks, s.grid.nbins)
    return {"weight": binned(key[inside], weight[inside], size).reshape(shape),
            "events": binned(key[inside], None, size).reshape(shape),
            "total": binned(block, weight, clock.blocks)}


def window_fits(t: np.ndarray, x: np.ndarray, starts: np.ndarray,
                window: int) -> tuple[np.ndarray, ...]:
    """For the windows of `window` events from each start: the least-squares
    velocity (slope of x against t), the mean time and position, and the
    weight (mean gap: the time a window stands for)."""
    import numpy as np
    index = starts[:, None] + np.arange(window)
    tt = t[index]
    t_mean = tt.mean(axis=1)
    dt = tt - t_mean[:, None]    # centred: no loss of precision on long records
    xx = x[index]
    x_mean = xx.mean(axis=1)
    slope = np.einsum("ij,ijk->ik", dt, xx - x_mean[:, None, :]) / (dt ** 2).sum(axis=1)[:, None]
    return slope, t_mean, x_mean, (tt[:, -1] - tt[:, 0]) / (window - 1)


def velocity_sums(events: Events, s: Settings, clock: Clock,
                  chunk: int = 50000) -> np.ndarray:
    """Per block and bin: [sum w, sum w v_r, sum w v_theta, sum w v_z] over the
    windows of s.window consecutive events of a segment (one per start), each
    at its mean position and time, velocity projected on the radial and
    azimuthal directions there."""
    import numpy as np
    n, w = len(events.time), s.window
    sums = np.zeros((clock.blocks * s.grid.nbins, 4))
    if n < w:
        return sums.reshape(clock.blocks, s.grid.nbins, 4)
    starts = np.flatnonzero(events.segment[w - 1:] == events.segment[:n - w + 1])
    for a in range(0, len(starts), chunk):
        v, t_mean, x_mean, weight = window_fits(events.time, events.position,
                                                starts[a:a + chunk], w)
        r, c, sn = cylindrical(x_mean, s.grid.axis)
        b = s.grid.locate(r, x_mean[:, 2])
        inside = b >= 0
        key = (clock.block(t_mean) * s.grid.nbins + b)[inside]
        comps = (np.ones_like(r), v[:, 0] * c + v[:, 1] * sn, -v[:, 0] * sn + v[:, 1] * c, v[:, 2])
        for k, comp in enumerate(comps):
            sums[:, k] += binned(key, (weight * comp)[inside], len(sums))
    return sums.reshape(clock.blocks, s.grid.nbins, 4)


@dataclass
class MsdSums:
    """The MSD fit's normal equations per block and bin: M (B, nbins, p, p)
    = sum X X^T and V (B, nbins, 4, p) = sum y X over the pairs of events
    (i, i + k), k = 1 .. lags, with X the powers of u = tau / tau_ref and y
    the squared displacement of the components (r, theta, z, x); pairs (B,
    nbins); and over the whole record, per lag k: the raw MSD (lags,
    nbins, 4), the pairs (lags, nbins) and the sum of tau (lags, nbins);
    and the normal equations of the intercept fit 2 s^2 + <v^2> tau^2 over
    all pairs of all bins (pooled_M (2, 2), pooled_V (4, 2))."""
    powers: tuple[int, ...]
    M: np.ndarray
    V: np.ndarray
    pairs: np.ndarray
    lag_msd: np.ndarray
    lag_pairs: np.ndarray
    lag_tau: np.ndarray
    pooled_M: np.ndarray
    pooled_V: np.ndarray


def pair_displacements(events: Events, k: int, axis: tuple[float, float]) -> tuple[np.ndarray, ...]:
    """The pairs (i, i + k) of one segment: tau, mean time, midpoint's r and
    z, the squared displacements (n, 4) along r, theta (the directions at
    the midpoint), z and the lab x, and the midpoint's cos, sin of phi."""
    import numpy as np
    same = events.segment[k:] == events.segment[:-k]
    t, x = events.time, events.position
    tau = (t[k:] - t[:-k])[same]
    t_mean = 0.5 * (t[k:] + t[:-k])[same]
    d = (x[k:] - x[:-k])[same]
    middle = 0.5 * (x[k:] + x[:-k])[same]
    r, c, sn = cylindrical(middle, axis)
    d_r = d[:, 0] * c + d[:, 1] * sn
    d_theta = -d[:, 0] * sn + d[:, 1] * c
    y = np.column_stack([d_r ** 2, d_theta ** 2, d[:, 2] ** 2, d[:, 0] ** 2])
    return tau, t_mean, r, middle[:, 2], y, c, sn


def msd_sums(events: Events, s: Settings, clock: Clock) -> MsdSums:
    """The sums of MsdSums over the lags 1 .. s.lags. With a known position
    error (s.error) the error's share of each pair, 2 (sx^2 cos^2 + sy^2
    sin^2) along r (likewise theta), 2 sz^2 along z, 2 sx^2 along x, is
    removed from y before the fit, which then has no intercept."""
    import numpy as np
    powers, nb, B, K = s.powers(), s.grid.nbins, clock.blocks, s.lags
    p = len(powers)
    M, V = np.zeros((B * nb, p, p)), np.zeros((B * nb, 4, p))
    pairs = np.zeros(B * nb)
    lag_msd, lag_pairs, lag_tau = np.zeros((K, nb, 4)), np.zeros((K, nb)), np.zeros((K, nb))
    pooled_M, pooled_V = np.zeros((2, 2)), np.zeros((4, 2))
    for k in range(1, K + 1):
        if len(events.time) <= k:
            break
        tau, t_mean, r, z, y, c, sn = pair_displacements(events, k, s.grid.axis)
        b = s.grid.locate(r, z)
        inside = b >= 0
        u = tau / events.tau_ref
        pooled = np.column_stack([np.ones_like(u), u ** 2])[inside]
        pooled_M += pooled.T @ pooled
        pooled_V += y[inside].T @ pooled
        lag_pairs[k - 1] = binned(b[inside], None, nb)
        lag_tau[k - 1] = binned(b[inside], tau[inside], nb)
        for comp in range(4):
            lag_msd[k - 1, :, comp] = binned(b[inside], y[inside, comp], nb)
        if s.error is not None:
            sx2, sy2, sz2 = (e ** 2 for e in s.error)
            y = y - 2.0 * np.column_stack([sx2 * c ** 2 + sy2 * sn ** 2,
                                           sx2 * sn ** 2 + sy2 * c ** 2,
                                           np.full_like(c, sz2), np.full_like(c, sx2)])
        key = (clock.block(t_mean) * nb + b)[inside]
        X = np.column_stack([u ** q for q in powers])[inside]
        pairs += binned(key, None, B * nb)
        for i in range(p):
            for j in range(i, p):
                M[:, i, j] += binned(key, X[:, i] * X[:, j], B * nb)
                M[:, j, i] = M[:, i, j]
            for comp in range(4):
                V[:, comp, i] += binned(key, y[inside, comp] * X[:, i], B * nb)
    with np.errstate(invalid="ignore", divide="ignore"):
        lag_msd /= lag_pairs[:, :, None]
    return MsdSums(powers, M.reshape(B, nb, p, p), V.reshape(B, nb, 4, p),
                   pairs.reshape(B, nb), lag_msd, lag_pairs, lag_tau, pooled_M, pooled_V)


def least_squares(M: np.ndarray, V: np.ndarray) -> np.ndarray:
    """The coefficients (..., 4, p) of the normal equations M (..., p, p) and
    V (..., 4, p); NaN where M is singular (too few pairs or lags)."""
    import numpy as np
    out = np.full(V.shape, np.nan)
    diagonal = np.diagonal(M, axis1=-2, axis2=-1)
    scale = np.sqrt(np.where(diagonal > 0.0, diagonal, 1.0))
    normalised = M / (scale[..., :, None] * scale[..., None, :])
    # The normalised Gram determinant is 1 for independent terms, 0 for none.
    valid = np.all(diagonal > 0.0, axis=-1) & (np.linalg.det(normalised) > 1e-10)
    if valid.any():
        solution = np.linalg.solve(M[valid], np.swapaxes(V[valid], -1, -2))
        out[valid] = np.swapaxes(solution, -1, -2)
    return out


# --------------------------------------------------------------------------
# The analysis: fields from the sums
# --------------------------------------------------------------------------

COMPONENTS = ("r", "theta", "z", "x")


def stream_function(j_z: np.ndarray, grid: Grid) -> tuple[np.ndarray, np.ndarray]:
    """psi at each bin's outer radial edge (..., nbins) and the rows' net
    flux N(z) (..., nz), as the package defines them (docs/physics.rst 6.6):
    P = sum of j_z (r2^2 - r1^2) / 2 outwards, psi = P - N (r^2 - R_lo^2) /
    (R_hi^2 - R_lo^2)."""
    import numpy as np
    edges = grid.r_edges()
    rows = j_z.reshape(j_z.shape[:-1] + (grid.nz, grid.nr))
    P = np.cumsum(rows * 0.5 * (edges[1:] ** 2 - edges[:-1] ** 2), axis=-1)
    net = P[..., -1]
    share = (edges[1:] ** 2 - edges[0] ** 2) / (edges[-1] ** 2 - edges[0] ** 2)
    psi = P - net[..., None] * share
    return psi.reshape(j_z.shape), net


def band_profiles(sums: dict[str, np.ndarray], out: dict[str, np.ndarray], s: Settings,
                  tau_ref: float) -> None:
    """T2_x, T2_z, Tf_x, Tf_z per radius over the band's rows (bin centres
    from band[0] to band[1], ends included): one MSD fit of all their pairs;
    Tf about each bin's own mean velocity (its v^2 weighted by its pairs)."""
    import numpy as np
    g = s.grid
    zc = g.z_centres()
    rows = (zc >= s.band[0] - 1e-9 * g.dz) & (zc <= s.band[1] + 1e-9 * g.dz)
    lead = sums["pairs"].shape[:-1]

    def band_rows(a: np.ndarray, tail: tuple[int, ...] = ()) -> np.ndarray:
        """a's bins as (..., rows of the band, nr) + tail."""
        return np.compress(rows, a.reshape(lead + (g.nz, g.nr) + tail), axis=len(lead))

    p = len(s.powers())
    M = band_rows(sums["M"], (p, p)).sum(axis=-4)
    V = band_rows(sums["V"], (4, p)).sum(axis=-4)
    T2 = 0.5 * s.mass * least_squares(M, V)[..., s.powers().index(2)] / tau_ref ** 2
    pairs = band_rows(sums["pairs"])
    fluctuation = {}
    for c, name in enumerate(("r", "theta", "z")):
        v = band_rows(out[f"v_{name}"])
        use = np.isfinite(v) & (pairs > 0)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean_v2 = np.where(use, pairs * v ** 2, 0.0).sum(-2) / np.where(use, pairs, 0).sum(-2)
        fluctuation[name] = T2[..., c] - 0.5 * s.mass * mean_v2
    out["r.T2_x"], out["r.T2_z"] = T2[..., 3], T2[..., 2]
    out["r.Tf_x"] = 0.5 * (fluctuation["r"] + fluctuation["theta"])
    out["r.Tf_z"] = fluctuation["z"]


def derive(sums: dict[str, np.ndarray], s: Settings, tau_ref: float) -> dict[str, np.ndarray]:
    """Every field from the sums of one window (the whole record, or each
    block along a leading axis): bin fields by column name, the height
    profiles as 'z.NAME', the band profiles as 'r.NAME'."""
    import numpy as np
    g = s.grid
    volume = g.volumes()
    total = sums["total"][..., None]
    out: dict[str, np.ndarray] = {}
    with np.errstate(invalid="ignore", divide="ignore"):
        out["count"] = s.grains * sums["weight"] / total
        out["eta"] = out["count"] * (math.pi * s.diameter ** 3 / 6.0) / volume
        vel = sums["velocity"]
        for k, name in ((1, "r"), (2, "theta"), (3, "z")):
            out[f"v_{name}"] = np.where(vel[..., 0] > 0, vel[..., k] / vel[..., 0], np.nan)
        # The number flux n v: the windows' time-weighted velocities per volume.
        out["j_r"] = s.grains * vel[..., 1] / (total * volume)
        out["j_z"] = s.grains * vel[..., 3] / (total * volume)
        square = least_squares(sums["M"], sums["V"])[..., s.powers().index(2)] / tau_ref ** 2
        for c, name in enumerate(COMPONENTS):
            out[f"T2_{name}"] = 0.5 * s.mass * square[..., c]
        for name in ("r", "theta", "z"):
            out[f"Tf_{name}"] = out[f"T2_{name}"] - 0.5 * s.mass * out[f"v_{name}"] ** 2
        out["Tf_x"] = 0.5 * (out["Tf_r"] + out["Tf_theta"])
        for form in ("T2", "Tf"):
            out[f"{form}_iso"] = 2.0 * out[f"{form}_x"] + out[f"{form}_z"]
        out["psi"], out["z.net_flux"] = stream_function(out["j_z"], g)
        row_weight = sums["weight"].reshape(sums["weight"].shape[:-1] + (g.nz, g.nr)).sum(-1)
        row_volume = g.ring_areas().sum() * g.dz
        out["z.eta"] = s.grains * row_weight / sums["total"][..., None] \
            * (math.pi * s.diameter ** 3 / 6.0) / row_volume
        band_profiles(sums, out, s, tau_ref)
    return out


def block_errors(blocks: np.ndarray) -> np.ndarray:
    """The standard error of the block values (axis 0): their standard
    deviation over sqrt(B), the blocks with a finite value only; NaN with
    fewer than two."""
    import numpy as np
    finite = np.isfinite(blocks)
    n = finite.sum(axis=0)
    values = np.where(finite, blocks, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = values.sum(axis=0) / n
        variance = (np.where(finite, blocks - mean, 0.0) ** 2).sum(axis=0) / (n - 1)
        return np.where(n >= 2, np.sqrt(variance / n), np.nan)


@dataclass
class PeptFields:
    """The fields of analyse: values and errors by name (bin fields (nbins,)
    in m, s, kg; 'z.NAME' (nz,), 'r.NAME' (nr,)), reliable (nbins,), the
    location events per bin, the settings, the record (events, segments,
    start, duration, source), the position error the MSD intercept gives
    (r, theta, z, x; m, over all bins), and the MSD table (lag_tau (lags,)
    the mean lag, msd (lags, nbins, 4) raw, pairs (lags, nbins))."""
    settings: Settings
    values: dict[str, np.ndarray]
    errors: dict[str, np.ndarray]
    reliable: np.ndarray
    events_in_bin: np.ndarray
    events: int
    segments: int
    start: float
    duration: float
    source: str
    tau_ref: float
    fitted_error: np.ndarray
    lag_tau: np.ndarray
    msd: np.ndarray
    msd_pairs: np.ndarray
    blocks: dict[str, np.ndarray] = field(default_factory=dict)

    def grid_of(self, name: str) -> np.ndarray:
        """A bin field as an (nz, nr) array (row = height)."""
        return self.values[name].reshape(self.settings.grid.nz, self.settings.grid.nr)


def analyse(trajectory: Trajectory, *, grains: int | None = None, diameter: float | None = None,
            mass: float | None = None, density: float | None = None,
            gravity: float | None = None, reduced: bool | None = None,
            r_range: Sequence[float] | None = None, z_range: Sequence[float] | None = None,
            dr: float | None = None, dz: float | None = None, sigma_units: bool = False,
            band: Sequence[float] | None = None, window: int = 20, lags: int = 10,
            blocks: int = 10, min_weight: float = 100.0, max_gap: float = 20.0,
            error: str | float | Sequence[float] = "fit", model: str = "quadratic",
            like: str | None = None) -> PeptFields:
    """The PEPT fields of a trajectory of location events (docs/annulus_pept.rst):
    occupancy packing fraction, windowed-differentiation velocities, MSD
    temperatures, their profiles and block errors. grains, diameter: of the
    bed (default: the header's); mass (kg) or density (kg/m^3, default 2500);
    gravity (m/s^2, default 9.81); reduced: the file's reduced units
    (default True); r_range, z_range, dr, dz: the grid in the file's length
    unit (in sigma with sigma_units; default R_i to R_o, base to base + 10
    sigma, sigma / 2); like: take grid, units and band from that field file
    instead (not with the grid, mass, density, gravity or reduced); band:
    (lo, hi) sigma above the base (default 2.5, 5, or like's); window:
    events per velocity fit; lags:
    the MSD fit's lags 1 .. lags (events); blocks: of equal time;
    min_weight: events for a reliable bin; max_gap: a gap above max_gap
    median gaps ends a segment; error: 'fit' (the MSD intercept) or the
    known position error (sx, sy, sz) in the file's length unit; model:
    'quadratic' (2 s^2 + <v^2> tau^2) or 'cubic' (+ c tau^3). ValueError
    for bad options, InputError for a trajectory that cannot be analysed."""
    s = analysis_settings(trajectory, dict(locals()))
    events = tracked_segments(trajectory, s.max_gap)
    start, end = float(events.time.min()), float(events.time.max())
    if not end > start:
        raise InputError(f"{trajectory.path}: the record has no duration")
    clock = Clock(start, end - start, s.blocks)
    sums = occupancy_sums(events, s, clock)
    sums["velocity"] = velocity_sums(events, s, clock)
    m = msd_sums(events, s, clock)
    sums.update(M=m.M, V=m.V, pairs=m.pairs)
    whole = derive({k: v.sum(axis=0) for k, v in sums.items()}, s, events.tau_ref)
    per_block = derive(sums, s, events.tau_ref)
    intercept = least_squares(m.pooled_M, m.pooled_V)[:, 0]
    with_events = sums["events"].sum(axis=0)
    import numpy as np
    reliable = (with_events >= s.min_weight) & ((sums["events"] > 0).sum(axis=0) >= 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        lag_tau = m.lag_tau.sum(axis=1) / m.lag_pairs.sum(axis=1)
    return PeptFields(
        settings=s, values=whole, errors={k: block_errors(v) for k, v in per_block.items()},
        reliable=reliable, events_in_bin=with_events, events=len(events.time),
        segments=events.segments, start=start, duration=end - start,
        source=trajectory.source, tau_ref=events.tau_ref,
        fitted_error=np.sqrt(np.clip(intercept, 0.0, None) / 2.0), lag_tau=lag_tau,
        msd=m.lag_msd, msd_pairs=m.lag_pairs, blocks=per_block)


# --------------------------------------------------------------------------
# The field files
# --------------------------------------------------------------------------

# The columns of FILE (those of annulus_field_file.cpp), each value with its
# error but the first five and the last, and the kind of unit of each.
FIELD_COLUMNS = ("eta", "v_r", "v_theta", "v_z", "T2_r", "T2_theta", "T2_z", "T2_x", "T2_iso",
                 "Tf_r", "Tf_theta", "Tf_z", "Tf_x", "Tf_iso", "j_r", "j_z", "psi")


def unit_kind(name: str) -> str:
    name = name.split(".")[-1]
    if name.startswith("v_"):
        return "velocity"
    if name.startswith("T"):
        return "temperature"
    if name.startswith("j_"):
        return "flux"
    if name in ("psi", "net_flux"):
        return "stream"
    return "none"


def scales(s: Settings) -> dict[str, float]:
    """Box (SI) to file units of each kind (the reduced units of the package)."""
    if not s.reduced:
        return dict.fromkeys(("length", "velocity", "temperature", "flux", "stream", "none"), 1.0)
    sigma, g = s.diameter, s.gravity
    return {"length": 1.0 / sigma, "velocity": 1.0 / math.sqrt(g * sigma),
            "temperature": 1.0 / (s.mass * g * sigma), "flux": sigma ** 3 / math.sqrt(g * sigma),
            "stream": math.sqrt(sigma / g), "none": 1.0}


NOT_MEASURED = (
    "# rolls: unclear code 0 strength nan strength_error nan order nan order_error nan "
    "upflow_r nan",
    "# roll analysis skipped: virtual PEPT (annulus-pept) classifies no rolls",
    "# roll criterion: wall_band nan bulk_fraction nan height_fraction nan flux_fraction nan "
    "significance nan cell_significance nan",
    "# roll rows: z_min nan bulk_rows 0 bulk_z nan nan bulk_top nan flux_threshold nan",
    "# inner wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan "
    "mean_down_flux nan error nan",
    "# outer wall: undecided band_edge_r nan rows 0 down 0 up 0 confidence nan "
    "mean_down_flux nan error nan",
    "# cells: 0 roll 0 eddy 0 cell 0",
    "# extremes: positive psi nan error nan r nan z nan negative psi nan error nan r nan z nan",
)


def field_header(f: PeptFields, what: str) -> list[str]:
    """The header lines every file of the set carries (those of the engine's
    files, with the roll analysis and the walls not measured)."""
    s, g = f.settings, f.settings.grid
    if s.reduced:
        units = ("# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / "
                 "(m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); "
                 f"sigma {s.diameter:.10g} m {s.mass:.10g} g {s.gravity:.10g}")
    else:
        units = "# units: box (the simulation's)"
    e = f.fitted_error
    used = ("fitted in each bin (the intercept)" if s.error is None else
            "known, sx sy sz " + " ".join(f"{v:.6g}" for v in s.error) + " m (removed)")
    fit = "2 s^2 + <v^2> tau^2" + (" + c tau^3" if s.model == "cubic" else "")
    return [
        f"# USER-ANNULUS fields, format {SUPPORTED_FORMAT}: {what}",
        f"# source: annulus-pept (virtual PEPT) of: {f.source}",
        f"# time: {f.start + f.duration:.10g}",
        f"# grid (box units): nr {g.nr} nz {g.nz} ntheta 1 r {g.r_lo:.10g} {g.r_hi:.10g} "
        f"z {g.z_lo:.10g} {g.z_hi:.10g} axis {g.axis[0]:.10g} {g.axis[1]:.10g}",
        units,
        f"# grains (box units): diameter {s.diameter:.10g} mass {s.mass:.10g}",
        f"# samples: {f.events} blocks: {s.blocks} samples_per_block: "
        f"{round(f.events / s.blocks)} weighting: occupancy min_weight: {s.min_weight:g}",
        f"# window (time units): start {f.start:.10g} block_duration "
        f"{f.duration / s.blocks:.10g}",
        *NOT_MEASURED,
        f"# pept: {f.events} location events of {s.grains} grains' tracer(s), {f.segments} "
        f"tracked segments (a gap over {s.max_gap:g} median gaps ends one), median gap "
        f"{f.tau_ref:.6g} s; samples are location events, min_weight in events",
        f"# pept: occupancy time-weighted (half the gaps to the neighbours); velocity: "
        f"least-squares line over {s.window} events at their mean position; temperature: MSD "
        f"fit {fit} over lags 1 to {s.lags} events, position error {used}",
        f"# pept: position error from the MSD intercept over all bins (box units): "
        f"r {e[0]:.6g} theta {e[1]:.6g} z {e[2]:.6g} x {e[3]:.6g}",
        "# pept: count = grains x time fraction; j = n v from the windows; psi from j_z; "
        "no roll classification, wall fluxes or modes (nan)",
    ]


def bin_lines(f: PeptFields) -> list[str]:
    g, k = f.settings.grid, scales(f.settings)
    r, z = g.r_centres(), g.z_centres()
    lines = ["# psi is at the bin's outer radial edge and the bin's height (psi = 0 at both "
             "walls: each row's net flux removed)",
             "# columns: ir iz r z count " + " ".join(f"{c} {c}_err" for c in FIELD_COLUMNS)
             + " reliable"]
    for iz in range(g.nz):
        for ir in range(g.nr):
            b = iz * g.nr + ir
            words = [f"{ir} {iz} {r[ir] * k['length']:.8g} {z[iz] * k['length']:.8g} "
                     f"{f.values['count'][b]:.8g}"]
            for c in FIELD_COLUMNS:
                scale = k[unit_kind(c)]
                words.append(f"{f.values[c][b] * scale:.8g} {f.errors[c][b] * scale:.4g}")
            words.append("1" if f.reliable[b] else "0")
            lines.append(" ".join(words))
    return lines


def height_lines(f: PeptFields) -> list[str]:
    g, k = f.settings.grid, scales(f.settings)
    v, e = f.values, f.errors
    lines = ["# net_flux: the row's net upward flux (psi units, 0 in a steady state); inner, "
             "outer: the walls' down-flux, not measured by PEPT (nan, state 0); bulk: 0",
             "# columns: iz z eta eta_err net_flux net_flux_err inner inner_err inner_state "
             "outer outer_err outer_state bulk"]
    for iz, z in enumerate(g.z_centres()):
        lines.append(f"{iz} {z * k['length']:.8g} {v['z.eta'][iz]:.8g} {e['z.eta'][iz]:.4g} "
                     f"{v['z.net_flux'][iz] * k['stream']:.8g} "
                     f"{e['z.net_flux'][iz] * k['stream']:.4g} nan nan 0 nan nan 0 0")
    return lines


def radial_lines(f: PeptFields) -> list[str]:
    g, k = f.settings.grid, scales(f.settings)
    lo, hi = f.settings.band
    lines = [f"# band: z from {lo * k['length']:.8g} to {hi * k['length']:.8g}",
             "# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err"]
    t = k["temperature"]
    for ir, r in enumerate(g.r_centres()):
        words = [f"{ir} {r * k['length']:.8g}"]
        for name in ("r.T2_x", "r.T2_z", "r.Tf_x", "r.Tf_z"):
            words.append(f"{f.values[name][ir] * t:.8g} {f.errors[name][ir] * t:.4g}")
        lines.append(" ".join(words))
    return lines


def roll_series_lines(f: PeptFields) -> list[str]:
    return ["# autocorrelation (lag 1, over blocks): psi_positive nan psi_negative nan order nan",
            "# no roll series: virtual PEPT classifies no rolls",
            "# columns: block t_start t_end psi_positive psi_negative inner_flux outer_flux "
            "order"]


def write_fields(fields: PeptFields, path: str) -> list[str]:
    """Writes FILE, FILE.z, FILE.r and FILE.rolls (format 2, the layout of
    annulus_field_file.cpp) and returns their paths. Every file is written to
    a temporary first and all replace the old ones together; a FILE.modes or
    FILE.blocks left by an earlier writing at path is removed (the set is
    replaced as a whole, and PEPT writes neither)."""
    sections = (("", "(r, z) bins", bin_lines), (".z", "profiles against height", height_lines),
                (".r", "radial temperature profiles over a height band", radial_lines),
                (".rolls", "roll series, one row per complete block", roll_series_lines))
    texts = [(path + suffix, "\n".join(field_header(fields, what) + lines(fields)) + "\n")
             for suffix, what, lines in sections]
    written = []
    try:
        for target, text in texts:
            with open(target + ".tmp", "w", encoding="utf-8") as handle:
                handle.write(text)
            written.append(target)
    except BaseException:
        for target, _ in texts:
            if os.path.exists(target + ".tmp"):
                os.remove(target + ".tmp")
        raise
    for target in written:
        os.replace(target + ".tmp", target)
    for stale in (path + ".modes", path + ".blocks"):
        if os.path.exists(stale):
            os.remove(stale)
    return written


# --------------------------------------------------------------------------
# The command line (tools/annulus-pept)
# --------------------------------------------------------------------------

def error_option(text: str) -> str | tuple[float, ...]:
    """'fit', or S or SX,SY,SZ (the file's length unit)."""
    if text == "fit":
        return text
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not 'fit', S or SX,SY,SZ") from None
    if len(values) not in (1, 3) or not all(math.isfinite(v) and v >= 0.0 for v in values):
        raise argparse.ArgumentTypeError(f"'{text}': one or three values >= 0")
    return values


def add_reading_options(parser: argparse.ArgumentParser) -> None:
    """The options of read_trajectory (a plain PEPT file's frame and units)."""
    group = parser.add_argument_group("the trajectory (lengths in its length unit)")
    group.add_argument("--units", metavar="LENGTH,TIME",
                       help="units of a plain 't x y z' file, e.g. mm,ms (default m,s; a "
                            "format-1 file's header gives its own)")
    group.add_argument("--axis", nargs=2, type=float, metavar=("X0", "Y0"),
                       help="the annulus axis (default: the header's, or 0 0)")
    group.add_argument("--base", type=float, help="the base's mean height (default: the "
                                                  "header's, or 0)")
    group.add_argument("--radii", nargs=2, type=float, metavar=("RI", "RO"),
                       help="inner and outer wall radii (RI 0: no inner wall)")
    group.add_argument("--grains", type=int, help="grains in the bed (default: the header's)")
    group.add_argument("--diameter", type=float, help="grain diameter (default: the header's)")


class Parser(argparse.ArgumentParser):
    """Every error as 'annulus-pept: error: ...' (also a subcommand's), exit 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        self.exit(2, f"{PROG}: error: {message}\n")


def make_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog=PROG, description="Virtual PEPT: the location events of a tracer trajectory "
                               "(emulate), the PEPT fields of them (analyse), and LAMMPS "
                               "tracer dumps as trajectories (from-dump); "
                               "docs/annulus_pept.rst.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=Parser)
    em = commands.add_parser("emulate", help="location events of a detector")
    em.add_argument("trajectory", metavar="TRAJ")
    em.add_argument("-o", "--out", required=True, metavar="OUT", help="the events (format 1)")
    em.add_argument("--interval", type=float, help="mean time between events, in the file's "
                                                   "time unit (default 1 ms)")
    em.add_argument("--random", action="store_true", help="exponential gaps (Poisson events)")
    em.add_argument("--error", type=error_option, default=(0.0,), metavar="S|SX,SY,SZ",
                    help="Gaussian position error per axis, file's length unit (default 0)")
    em.add_argument("--smearing", type=float, default=0.0, metavar="W",
                    help="average positions over W (file's time unit; default 0)")
    em.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    add_reading_options(em)
    an = commands.add_parser("analyse", help="PEPT fields as a field-file set")
    an.add_argument("trajectory", metavar="TRAJ")
    an.add_argument("-o", "--out", required=True, metavar="FIELDS",
                    help="the field file (FIELDS, FIELDS.z, FIELDS.r, FIELDS.rolls)")
    add_reading_options(an)
    grid = an.add_argument_group("grid and units")
    grid.add_argument("--like", metavar="FILE", help="the grid, units and band of a field file")
    grid.add_argument("--sigma", action="store_true",
                      help="the grid options in grain diameters")
    grid.add_argument("--r-range", nargs=2, type=float, metavar=("LO", "HI"))
    grid.add_argument("--z-range", nargs=2, type=float, metavar=("LO", "HI"))
    grid.add_argument("--dr", type=float)
    grid.add_argument("--dz", type=float)
    grid.add_argument("--box", action="store_true", help="box (SI) units, not reduced")
    grid.add_argument("--mass", type=float, help="grain mass, kg")
    grid.add_argument("--density", type=float, help="grain density, kg/m^3 (default 2500)")
    grid.add_argument("--gravity", type=float, help="m/s^2 (default 9.81)")
    method = an.add_argument_group("estimators")
    method.add_argument("--band", nargs=2, type=float, metavar=("LO", "HI"),
                        help="band of the radial profiles, sigma above the base (2.5 5, or "
                             "--like's)")
    method.add_argument("--window", type=int, default=20, help="events per velocity fit (20)")
    method.add_argument("--lags", type=int, default=10, help="MSD lags 1..K in events (10)")
    method.add_argument("--error", type=error_option, default="fit", metavar="fit|S|SX,SY,SZ",
                        help="position error: fitted (default) or known (file's length unit)")
    method.add_argument("--cubic", action="store_true", help="MSD model with a tau^3 term")
    method.add_argument("--blocks", type=int, default=10, help="blocks of equal time (10)")
    method.add_argument("--min-events", type=float, default=100.0,
                        help="events for a reliable bin (100)")
    method.add_argument("--max-gap", type=float, default=20.0,
                        help="a gap over this many median gaps ends a segment (20)")
    dump = commands.add_parser("from-dump", help="a LAMMPS dump of tracers as a trajectory")
    dump.add_argument("dump", metavar="DUMP", help="dump custom ... id x y z (dump_modify time yes)")
    dump.add_argument("-o", "--out", required=True, metavar="OUT", help="the trajectory")
    dump.add_argument("--units", default="m,s", metavar="LENGTH,TIME",
                      help="units of the dump (default m,s: LAMMPS units si)")
    dump.add_argument("--timestep", type=float,
                      help="timestep size, for a dump without ITEM: TIME (dump's time unit)")
    dump.add_argument("--axis", nargs=2, type=float, default=(0.0, 0.0), metavar=("X0", "Y0"),
                      help="the annulus axis (dump units; default 0 0)")
    dump.add_argument("--base", type=float, default=0.0, help="the base's mean height (0)")
    dump.add_argument("--radii", nargs=2, type=float, required=True, metavar=("RI", "RO"),
                      help="inner and outer wall radii (dump units; RI 0: no inner wall)")
    dump.add_argument("--grains", type=int, required=True, help="grains in the bed")
    dump.add_argument("--diameter", type=float, required=True, help="grain diameter (dump units)")
    return parser


def run_from_dump(args: argparse.Namespace) -> list[str]:
    from . import lammps_tracers
    length_unit, time_unit = unit_factors(args.units, "--units")
    frame = lammps_tracers.Frame(axis=tuple(args.axis), base=args.base, radii=tuple(args.radii),
                                 grains=args.grains, diameter=args.diameter)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    lammps_tracers.convert(args.dump, args.out, frame, length_unit=length_unit,
                           time_unit=time_unit, timestep=args.timestep)
    return [args.out]


def read_option_trajectory(args: argparse.Namespace) -> Trajectory:
    return read_trajectory(args.trajectory, units=args.units, axis=args.axis, base=args.base,
                           radii=args.radii, grains=args.grains, diameter=args.diameter)


def run_emulate(args: argparse.Namespace) -> list[str]:
    if args.error == "fit":
        raise ValueError("--error of emulate is S or SX,SY,SZ (the error to add), not 'fit'")
    traj = read_option_trajectory(args)
    interval = 1e-3 if args.interval is None else args.interval * traj.time_unit
    events = emulate(traj, interval, random=args.random,
                     position_error=[e * traj.length_unit for e in error_triple(
                         args.error, "--error")],
                     smearing=args.smearing * traj.time_unit, seed=args.seed)
    events.path = args.out
    directory = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(directory, exist_ok=True)
    write_trajectory(events, args.out)
    return [args.out]


def run_analyse(args: argparse.Namespace) -> list[str]:
    traj = read_option_trajectory(args)
    fields = analyse(traj, mass=args.mass, density=args.density, gravity=args.gravity,
                     reduced=False if args.box else None, r_range=args.r_range,
                     z_range=args.z_range,
                     dr=args.dr, dz=args.dz, sigma_units=args.sigma, band=args.band,
                     window=args.window, lags=args.lags, blocks=args.blocks,
                     min_weight=args.min_events, max_gap=args.max_gap, error=args.error,
                     model="cubic" if args.cubic else "quadratic", like=args.like)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    written = write_fields(fields, args.out)
    e = fields.fitted_error / traj.length_unit
    print(f"{PROG}: {fields.events} events over {fields.duration:.6g} s in {fields.segments} "
          f"segments; {int(fields.reliable.sum())} of {fields.settings.grid.nbins} bins "
          f"reliable; position error from the MSD intercept r {e[0]:.3g} theta {e[1]:.3g} "
          f"z {e[2]:.3g} x {e[3]:.3g} (file units)")
    return written


def main(argv: Sequence[str] | None = None) -> int:
    parser = make_parser()
    args = parser.parse_args(argv)
    try:
        import numpy  # noqa: F401
    except ImportError:
        print(f"{PROG}: error: needs python3-numpy", file=sys.stderr)
        return 1
    interval, smearing = getattr(args, "interval", None), getattr(args, "smearing", 0.0)
    if interval is not None and not (math.isfinite(interval) and interval > 0.0):
        parser.error("--interval must be > 0")
    if not (math.isfinite(smearing) and smearing >= 0.0):
        parser.error("--smearing must be >= 0")
    try:
        run = {"emulate": run_emulate, "analyse": run_analyse, "from-dump": run_from_dump}
        written = run[args.command](args)
    except ValueError as error:
        parser.error(str(error))
    except InputError as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"{PROG}: error: cannot write {error.filename or args.out}: {error.strerror}",
              file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0
