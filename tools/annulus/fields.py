"""The field-file reader of USER-ANNULUS: FILE (one row per (r, z) bin) of
fix annulus/ave or annulus-edmd and its companions FILE.z, FILE.r,
FILE.rolls and FILE.modes (src/USER-ANNULUS/annulus_field_file.cpp,
format 2), read and checked as one data set (docs/python.rst).

Columns are found by name from the '# columns:' header line; every header
line is parsed into FieldFile.meta (see HEADER_LINES). A companion whose
shared header lines (SHARED_LINES) differ from FILE's is refused: the files
were not written together. numpy is imported where it is used, so that the
tools can report its absence.
"""
from __future__ import annotations

import os
import re
from collections.abc import Collection, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np

SUPPORTED_FORMAT = 2


class InputError(Exception):
    """A missing, unreadable or malformed input file."""


# --------------------------------------------------------------------------
# Reading the files
# --------------------------------------------------------------------------

# The roll classes with their codes, the wall verdicts, and the senses, kinds
# and boundaries of the listed cells (src/USER-ANNULUS/annulus_rolls.h).
ROLL_CLASSES = {"unclear": 0, "clockwise": 1, "counterclockwise": 2, "double": 3}
WALL_VERDICTS = ("carries", "free", "undecided")
CELL_SENSES = ("clockwise", "counterclockwise")
CELL_KINDS = ("roll", "eddy", "cell")
BOUNDARIES = ("inner", "outer", "base")
# The kinds of collision of the '# contacts KIND:' lines (hard-sphere engine).
CONTACT_KINDS = ("grains", "base", "inner", "outer", "lid")

# The header lines by their layout after '# ': '{name}' is one value, kept
# under that name in FieldFile.meta[key] (a whole number for the names of
# INTEGER_VALUES, the word itself for WORD_VALUES, else a number, which may
# be nan or inf). 'cells' holds the '# cell K:' lines, a list in order;
# 'contacts' the '# contacts KIND:' lines, a dict by kind.
WALL_LAYOUT = ("{verdict} band_edge_r {band_edge_r} rows {rows} down {down} up {up} "
               "confidence {confidence} mean_down_flux {mean_down_flux} error {error}")
HEADER_LINES = {
    "grid": "grid (box units): nr {nr} nz {nz} ntheta {ntheta} r {r_lo} {r_hi} z {z_lo} {z_hi} "
            "axis {x0} {y0}",
    "grains": "grains (box units): diameter {diameter} mass {mass}",
    "samples": "samples: {samples} blocks: {blocks} samples_per_block: {samples_per_block} "
               "weighting: {weighting} min_weight: {min_weight}",
    "window": "window (time units): start {start} block_duration {block_duration}",
    "rolls": "rolls: {name} code {code} strength {strength} strength_error {strength_error} "
             "order {order} order_error {order_error} upflow_r {upflow_r}",
    "criterion": "roll criterion: wall_band {wall_band} bulk_fraction {bulk_fraction} "
                 "height_fraction {height_fraction} flux_fraction {flux_fraction} "
                 "significance {significance} cell_significance {cell_significance}",
    "roll_rows": "roll rows: z_min {z_min} bulk_rows {bulk_rows} bulk_z {bulk_z_lo} {bulk_z_hi} "
                 "bulk_top {bulk_top} flux_threshold {flux_threshold}",
    "inner_wall": "inner wall: " + WALL_LAYOUT,
    "outer_wall": "outer wall: " + WALL_LAYOUT,
    "cell_counts": "cells: {count} roll {roll} eddy {eddy} cell {cell}",
    "cells": "cell {number}: {sense} {kind} psi {psi} error {error} r {r} z {z} "
             "extent_r {r_min} {r_max} extent_z {z_min} {z_max} centre {r_centre} {z_centre} "
             "edges {edges} height_share {height_share} touches {touches}",
    "extremes": "extremes: positive psi {positive_psi} error {positive_error} r {positive_r} "
                "z {positive_z} negative psi {negative_psi} error {negative_error} "
                "r {negative_r} z {negative_z}",
    "walls": "walls: e_iw {e_iw} e_ow {e_ow} equal-dissipation e_ow (Eq. 5) {e_ow_equal}",
    "band": "band: z from {lo} to {hi}",
    "contacts": "contacts {contact}: collisions {collisions} tc_elastic_share {tc_elastic_share} "
                "graze_share {graze_share} dissipated {dissipated} e_set {e_set} e_energy {e_energy} "
                "e_collision {e_collision}",
    "autocorrelation": "autocorrelation (lag 1, over blocks): psi_positive {psi_positive} "
                       "psi_negative {psi_negative} order {order}",
}
INTEGER_VALUES = {"nr", "nz", "ntheta", "samples", "blocks", "samples_per_block", "code",
                  "bulk_rows", "rows", "down", "up", "count", "roll", "eddy", "cell", "number",
                  "edges", "collisions"}
WORD_VALUES = {"name", "weighting", "verdict", "sense", "kind", "touches", "contact"}
# In every file of a set (FILE and its companions); '# walls:' only with an
# inner wall, '# band:' in FILE.r, '# autocorrelation' in FILE.rolls.
REQUIRED_LINES = ("grid", "units", "grains", "samples", "window", "rolls", "criterion",
                  "roll_rows", "inner_wall", "outer_wall", "cell_counts", "extremes")


def header_pattern(layout: str) -> re.Pattern[str]:
    """The regular expression of a header line's layout (HEADER_LINES)."""
    body = re.sub(r"\\\{(\w+)\\\}", r"(?P<\1>\\S+)", re.escape(layout))
    return re.compile(r"^# " + body + r"\s*$")


def header_prefix(layout: str) -> str:
    """What starts a header line of this layout: its words up to the first ':'
    or, when a value comes first ('cell {number}:'), up to that value."""
    colon, brace = layout.find(":"), layout.find("{")
    return "# " + layout[:colon + 1 if 0 <= colon < brace else brace]


HEADER_PARSERS = [(key, header_prefix(layout), header_pattern(layout))
                  for key, layout in HEADER_LINES.items()]


def line_name(key: str) -> str:
    """How a message names the header line of a meta key: '# roll rows:'."""
    if key not in HEADER_LINES:
        return f"'# {key}:'"
    return f"'{header_prefix(HEADER_LINES[key]).rstrip()}'"


def to_float(text: str, where: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{where}: '{text}' is not a number") from None


def header_values(found: re.Match[str], where: str) -> dict[str, Any]:
    """The values of a matched header line, converted by their names."""
    out = {}
    for name, text in found.groupdict().items():
        if name in WORD_VALUES:
            out[name] = text
        elif name in INTEGER_VALUES:
            if not re.fullmatch(r"[-+]?\d+", text):
                raise InputError(f"{where}: {name} '{text}' is not a whole number")
            out[name] = int(text)
        else:
            out[name] = to_float(text, where)
    return out


def one_of(value: str, allowed: Collection[str], what: str, where: str) -> str:
    if value not in allowed:
        raise InputError(f"{where}: unknown {what} '{value}' (expected "
                         f"{', '.join(allowed)})")
    return value


def shape_header(key: str, v: dict[str, Any], where: str) -> Any:
    """Checks a header line's values and gives them their shape in meta."""
    if key == "grid":
        if v["nr"] < 1 or v["nz"] < 1 or v["ntheta"] < 1 or not v["r_hi"] > v["r_lo"] \
                or not v["z_hi"] > v["z_lo"]:
            raise InputError(f"{where}: impossible grid")
    elif key == "rolls":
        one_of(v["name"], ROLL_CLASSES, "roll class", where)
        if v["code"] != ROLL_CLASSES[v["name"]]:
            raise InputError(f"{where}: class {v['name']} with code {v['code']} (expected "
                             f"{ROLL_CLASSES[v['name']]})")
    elif key in ("inner_wall", "outer_wall"):
        one_of(v["verdict"], WALL_VERDICTS, "wall verdict", where)
    elif key == "cells":
        # The layout of annulus-rolls --json: pairs as lists, touches by name.
        one_of(v["sense"], CELL_SENSES, "cell sense", where)
        one_of(v["kind"], CELL_KINDS, "cell kind", where)
        touched = [] if v["touches"] == "none" else v["touches"].split(",")
        for name in touched:
            one_of(name, BOUNDARIES, "boundary", where)
        v["touches"] = {name: name in touched for name in BOUNDARIES}
        for pair, (lo, hi) in (("extent_r", ("r_min", "r_max")), ("extent_z", ("z_min", "z_max")),
                               ("centre", ("r_centre", "z_centre"))):
            v[pair] = [v.pop(lo), v.pop(hi)]
    elif key == "extremes":
        v = {side: {name: v[f"{side}_{name}"] for name in ("psi", "error", "r", "z")}
             for side in ("positive", "negative")}
    elif key == "band":
        v = (v["lo"], v["hi"])
    elif key == "contacts":
        one_of(v["contact"], CONTACT_KINDS, "kind of contact", where)
    return v


def read_text_lines(path: str) -> list[str]:
    """The lines of a text file; InputError (naming the file) when it is missing,
    a directory, not UTF-8 text or unreadable."""
    try:
        with open(path, "r", encoding="utf-8", errors="strict") as handle:
            return handle.read().splitlines()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror}") from None


class FieldFile:
    """One file: its header values (meta, by the keys of HEADER_LINES, and
    units, source, time) and its columns (numpy arrays by name)."""

    def __init__(self, path: str, required_columns: Sequence[str],
                 allow_empty: bool = False) -> None:
        import numpy as np
        self.path = path
        self.meta: dict[str, Any] = {"cells": [], "contacts": {}}
        # The lines as read, by meta key: what SHARED_LINES compares.
        self.header_lines: dict[str, str] = {}
        self.columns: list[str] | None = None
        lines = read_text_lines(path)
        if not lines:
            raise InputError(f"{path}: empty file")
        first = re.match(r"^# USER-ANNULUS fields, format (\d+): (.*)$", lines[0])
        if not first:
            raise InputError(f"{path}:1: not a USER-ANNULUS field file (expected "
                             "'# USER-ANNULUS fields, format N: ...')")
        if int(first.group(1)) == 1:
            raise InputError(f"{path}:1: format 1 is no longer read (only format "
                             f"{SUPPORTED_FORMAT}, with the walls' down-flux classification, "
                             "is): rerun the scene")
        if int(first.group(1)) != SUPPORTED_FORMAT:
            raise InputError(f"{path}:1: format {first.group(1)} is not supported "
                             f"(only format {SUPPORTED_FORMAT} is read)")
        self.what = first.group(2)
        rows = []
        for number, line in enumerate(lines[1:], start=2):
            where = f"{path}:{number}"
            if not line.strip():
                continue
            if line.startswith("#"):
                self._header_line(line, where)
                continue
            if self.columns is None:
                raise InputError(f"{where}: data before the '# columns:' header line")
            fields = line.split()
            if len(fields) != len(self.columns):
                raise InputError(f"{where}: {len(fields)} values, but the '# columns:' "
                                 f"line names {len(self.columns)}")
            rows.append([to_float(f, where) for f in fields])
        if self.columns is None:
            raise InputError(f"{path}: no '# columns:' header line")
        if not rows and not allow_empty:
            raise InputError(f"{path}: no data rows")
        missing = [c for c in required_columns if c not in self.columns]
        if missing:
            raise InputError(f"{path}: missing column(s) {', '.join(missing)} in the "
                             "'# columns:' line")
        table = np.array(rows, dtype=float).reshape(len(rows), len(self.columns))
        self.data: dict[str, np.ndarray] = {name: table[:, i]
                                            for i, name in enumerate(self.columns)}
        self.rows = len(rows)
        for key in REQUIRED_LINES:
            if key not in self.meta:
                raise InputError(f"{path}: no {line_name(key)} header line")
        counts, cells = self.meta["cell_counts"], self.meta["cells"]
        listed = {kind: sum(c["kind"] == kind for c in cells) for kind in CELL_KINDS}
        if counts["count"] != len(cells) or any(counts[k] != listed[k] for k in CELL_KINDS):
            raise InputError(f"{path}: the '# cells:' line counts {counts['count']} cells ("
                             + ", ".join(f"{counts[k]} {k}" for k in CELL_KINDS)
                             + f"), but {len(cells)} '# cell K:' lines follow ("
                             + ", ".join(f"{listed[k]} {k}" for k in CELL_KINDS) + ")")

    def _header_line(self, line: str, where: str) -> None:
        if line.startswith("# columns:"):
            if self.columns is not None:
                raise InputError(f"{where}: a second '# columns:' line")
            names = line[len("# columns:"):].split()
            if not names:
                raise InputError(f"{where}: '# columns:' names no columns")
            if len(set(names)) != len(names):
                raise InputError(f"{where}: a column is named twice")
            self.columns = names
            return
        if line.startswith("# units:"):
            text = line[len("# units:"):].strip()
            if text.startswith("reduced"):
                found = re.search(r"sigma (\S+) m (\S+) g (\S+)\s*$", text)
                if not found:
                    raise InputError(f"{where}: reduced units without 'sigma S m M g G'")
                sigma, mass, gravity = (to_float(v, where) for v in found.groups())
                if not (sigma > 0 and mass > 0 and gravity > 0):
                    raise InputError(f"{where}: sigma, m and g must be > 0")
                self.meta["units"] = {"reduced": True, "sigma": sigma, "mass": mass,
                                      "gravity": gravity}
            elif text.startswith("box"):
                self.meta["units"] = {"reduced": False}
            else:
                raise InputError(f"{where}: unknown units '{text}' (expected reduced or box)")
            self.header_lines["units"] = line.strip()
            return
        for key, prefix, pattern in HEADER_PARSERS:
            if not line.startswith(prefix):
                continue
            found = pattern.match(line)
            # Recognised prefixes with an unexpected layout are errors.
            if not found:
                raise InputError(f"{where}: malformed header line (expected '# "
                                 f"{HEADER_LINES[key]}'): {line.strip()}")
            values = shape_header(key, header_values(found, where), where)
            if key == "cells":
                if values["number"] != len(self.meta["cells"]) + 1:
                    raise InputError(f"{where}: cell {values['number']} after "
                                     f"{len(self.meta['cells'])} cells (expected cell "
                                     f"{len(self.meta['cells']) + 1})")
                self.meta["cells"].append(values)
                return
            if key == "contacts":
                if values["contact"] in self.meta["contacts"]:
                    raise InputError(f"{where}: a second '# contacts {values['contact']}:' line")
                self.meta["contacts"][values.pop("contact")] = values
                return
            if key in self.meta:
                raise InputError(f"{where}: a second {line_name(key)} line")
            self.meta[key] = values
            self.header_lines[key] = line.strip()
            return
        # Other comments (notes on the columns) are kept as they are.
        found = re.match(r"^# (source|time): (.*)$", line)
        if found:
            self.meta[found.group(1)] = found.group(2).strip()

    def need(self, key: str) -> Any:
        if key not in self.meta:
            raise InputError(f"{self.path}: no {line_name(key)} header line")
        return self.meta[key]


# --------------------------------------------------------------------------
# The data set: all files, checked for consistency
# --------------------------------------------------------------------------

BIN_COLUMNS = ["ir", "iz", "r", "z", "count", "eta", "eta_err", "v_r", "v_z", "T2_z", "T2_z_err",
               "T2_x", "T2_x_err", "Tf_z", "Tf_z_err", "Tf_x", "Tf_x_err", "psi", "psi_err",
               "reliable"]
Z_COLUMNS = ["iz", "z", "eta", "eta_err", "inner", "inner_err", "inner_state", "outer",
             "outer_err", "outer_state", "bulk"]
R_COLUMNS = ["ir", "r", "T2_x", "T2_x_err", "T2_z", "T2_z_err", "Tf_x", "Tf_x_err", "Tf_z",
             "Tf_z_err"]
MODE_COLUMNS = ["m", "amplitude", "floor_independent", "floor_one_sample"]
ROLL_SERIES_COLUMNS = ["block", "t_start", "t_end", "psi_positive", "psi_negative",
                       "inner_flux", "outer_flux", "order"]
# Header lines that must be the same in FILE and its companions.
SHARED_LINES = ("grid", "units", "samples", "window", "rolls")


class DataSet:
    """A field file with its companions, checked together: bins (FILE), and
    z_profile (FILE.z), r_profile (FILE.r), modes (FILE.modes) and
    roll_series (FILE.rolls), None where the file is absent; the grid (nr,
    nz, ntheta, r_lo .. z_hi, dr, dz, edges and centres, in the units of
    the columns: sigma with reduced units) and the reliable bins as an (nz,
    nr) mask. InputError names a file that does not fit: a grid, indices or
    centres the '# grid' line does not give, or a companion whose shared
    header lines (SHARED_LINES) differ from FILE's."""

    def __init__(self, path: str, band_only: bool = False) -> None:
        import numpy as np
        self.path = path
        self.bins = FieldFile(path, BIN_COLUMNS)
        self.units = self.bins.meta["units"]
        grid = self.bins.need("grid")
        self.nr, self.nz, self.ntheta = grid["nr"], grid["nz"], grid["ntheta"]
        scale = 1.0 / self.units["sigma"] if self.units["reduced"] else 1.0
        self.r_lo, self.r_hi = grid["r_lo"] * scale, grid["r_hi"] * scale
        self.z_lo, self.z_hi = grid["z_lo"] * scale, grid["z_hi"] * scale
        self.dr = (self.r_hi - self.r_lo) / self.nr
        self.dz = (self.z_hi - self.z_lo) / self.nz
        self.r_edges = self.r_lo + self.dr * np.arange(self.nr + 1)
        self.z_edges = self.z_lo + self.dz * np.arange(self.nz + 1)
        self.r_centres = self.r_edges[:-1] + 0.5 * self.dr
        self.z_centres = self.z_edges[:-1] + 0.5 * self.dz

        d = self.bins.data
        if self.bins.rows != self.nr * self.nz:
            raise InputError(f"{path}: {self.bins.rows} rows, but the grid has "
                             f"{self.nr} x {self.nz} = {self.nr * self.nz} bins")
        ir, iz = d["ir"], d["iz"]
        if not (np.all(ir == np.round(ir)) and np.all(iz == np.round(iz))
                and ir.min() >= 0 and ir.max() < self.nr and iz.min() >= 0
                and iz.max() < self.nz):
            raise InputError(f"{path}: bin indices ir, iz outside the grid")
        ir, iz = ir.astype(int), iz.astype(int)
        seen = np.zeros((self.nz, self.nr), dtype=int)
        np.add.at(seen, (iz, ir), 1)
        if np.any(seen != 1):
            raise InputError(f"{path}: some (ir, iz) bins appear twice or not at all")
        if not np.all(np.isin(d["reliable"], (0.0, 1.0))):
            raise InputError(f"{path}: column 'reliable' must be 0 or 1")
        tolerance = 1e-6 * max(abs(self.r_hi), abs(self.z_hi), self.dr, self.dz)
        if np.any(np.abs(d["r"] - self.r_centres[ir]) > tolerance + 1e-7 * np.abs(d["r"])) or \
                np.any(np.abs(d["z"] - self.z_centres[iz]) > tolerance + 1e-7 * np.abs(d["z"])):
            raise InputError(f"{path}: bin centres r, z do not match the '# grid' line "
                             "and the units")
        self._ir, self._iz = ir, iz
        self.reliable = self.grid_of("reliable") > 0.5

        self.z_profile: FieldFile | None = self._companion(".z", Z_COLUMNS, self.nz, "iz")
        self.r_profile: FieldFile | None = self._companion(".r", R_COLUMNS, self.nr, "ir")
        if self.r_profile is not None:
            self.r_profile.need("band")
        self.modes: FieldFile | None = self._companion(".modes", MODE_COLUMNS, None, "m")
        if self.modes is not None:
            m = self.modes.data["m"]
            if not np.all(m == np.arange(len(m))):
                raise InputError(f"{self.modes.path}: modes must be m = 0, 1, 2, ... in order")
        self.roll_series: FieldFile | None = self._companion(
            ".rolls", ROLL_SERIES_COLUMNS, None, "block", allow_empty=True)
        if self.roll_series is not None:
            self.roll_series.need("autocorrelation")
            block = self.roll_series.data["block"]
            if not np.all(block == np.arange(1, len(block) + 1)):
                raise InputError(f"{self.roll_series.path}: blocks must be 1, 2, 3, ... in order")
        if band_only and self.r_profile is None:
            raise InputError(f"{path}.r: no such file (needed for --band-only)")

    def _companion(self, suffix: str, columns: Sequence[str], rows: int | None, index: str,
                   allow_empty: bool = False) -> FieldFile | None:
        import numpy as np
        path = self.path + suffix
        if not os.path.exists(path):
            return None
        f = FieldFile(path, columns, allow_empty)
        for key in SHARED_LINES:
            if f.header_lines[key] != self.bins.header_lines[key]:
                raise InputError(f"{path}: its {line_name(key)} line differs from that of "
                                 f"{self.path}: the files were not written together")
        if rows is not None:
            if f.rows != rows or not np.all(f.data[index] == np.arange(rows)):
                raise InputError(f"{path}: expected {rows} rows with {index} = 0..{rows - 1}")
        return f

    def grid_of(self, column: str) -> np.ndarray:
        """A bin column as an (nz, nr) array (row = height)."""
        import numpy as np
        out = np.full((self.nz, self.nr), np.nan)
        out[self._iz, self._ir] = self.bins.data[column]
        return out

    def masked(self, column: str) -> np.ma.MaskedArray:
        import numpy as np
        values = self.grid_of(column)
        return np.ma.masked_where(~self.reliable | ~np.isfinite(values), values)

    def height_profile(self, column: str) -> tuple[np.ndarray, np.ndarray]:
        """Count-weighted mean of a bin column over the reliable bins of each
        row, and its error from the bins' errors (bins taken as independent);
        NaN in rows without a reliable bin."""
        import numpy as np
        w = self.grid_of("count")
        v, e = self.grid_of(column), self.grid_of(column + "_err")
        use = self.reliable & np.isfinite(v) & np.isfinite(e) & (w > 0)
        w = np.where(use, w, 0.0)
        total = w.sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            value = np.where(total > 0, (w * np.where(use, v, 0.0)).sum(axis=1) / total, np.nan)
            error = np.where(total > 0, np.sqrt((w ** 2 * np.where(use, e, 0.0) ** 2).sum(axis=1))
                             / total, np.nan)
        return value, error

    def same_grid(self, other: DataSet) -> None:
        """Raises InputError unless other has the grid and the units of self."""
        import numpy as np
        if self.units["reduced"] != other.units["reduced"] or (self.nr, self.nz) != \
                (other.nr, other.nz) or not (
                np.allclose(self.r_edges, other.r_edges, rtol=1e-6, atol=1e-9 * self.dr)
                and np.allclose(self.z_edges, other.z_edges, rtol=1e-6, atol=1e-9 * self.dz)):
            raise InputError(f"{other.path}: its grid or units differ from those of {self.path} "
                             f"({other.nr} x {other.nz} bins against {self.nr} x {self.nz}): "
                             "side-by-side figures need the same bins")

    # Labels ------------------------------------------------------------------

    def label(self, kind: str, symbol: str | None = None) -> str:
        reduced = self.units["reduced"]
        if kind == "length":
            return rf"${symbol}/\sigma$" if reduced else f"${symbol}$ [distance]"
        if kind == "temperature":
            return rf"${symbol}/(m g \sigma)$" if reduced else f"${symbol}$ [energy]"
        if kind == "velocity":
            return rf"${symbol}/\sqrt{{g \sigma}}$" if reduced else f"${symbol}$ [velocity]"
        if kind == "psi":
            return r"$\psi \sqrt{\sigma/g}$" if reduced else r"$\psi$ [1/time]"
        if kind == "flux":    # a flux in the units of psi
            return symbol + (r" $\times \sqrt{\sigma/g}$" if reduced else " [1/time]")
        if kind == "eta":
            return r"packing fraction $\eta$"
        raise ValueError(kind)

    def subtitle(self) -> str:
        s = self.bins.meta.get("samples")
        parts = [os.path.basename(self.path)]
        if "time" in self.bins.meta:
            parts.append(f"t = {self.bins.meta['time']}")
        if s:
            parts.append(f"{s['samples']} samples, {s['blocks']} "
                         + ("block" if s["blocks"] == 1 else "blocks"))
        parts.append("reduced units" if self.units["reduced"] else "box units")
        return ", ".join(parts)



def read_fields(path: str, band_only: bool = False) -> DataSet:
    """The data set of the field file at path and its companions, checked
    (InputError names the file and the problem); band_only: FILE.r is
    required."""
    return DataSet(path, band_only=band_only)
