"""The sweep file of tools/annulus-sweep (docs/annulus_sweep.rst): the scene,
the engine, the overrides of every point and the swept keys with their
values (lists, ranges, a grid over several keys, explicit points), and the
Slurm settings. YAML (read with python3-yaml), or JSON, which is YAML too
and needs nothing else. Every problem raises UsageError naming the file and
the key.
"""
from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import re
from typing import Any

from .sweep_run import OUTPUT_KEYS, UsageError, canonical, value_text, yaml_text

TOP_KEYS = ("description", "scene", "engine", "seed", "set", "grid", "points", "lammps",
            "slurm")
LAMMPS_KEYS = ("law", "contact_time", "steps_per_contact", "ranks", "mpirun")
LAMMPS_DEFAULTS = {"law": "hooke", "contact_time": 1.0e-4, "steps_per_contact": 50.0,
                   "ranks": 1, "mpirun": "mpirun -np {ranks}"}
SLURM_KEYS = ("partition", "account", "qos", "time", "mem", "cpus_per_task", "ntasks",
              "throttle", "job_name", "options", "table_job", "max_array")
RANGE_KEYS = ("from", "to", "count", "step", "scale", "unit")
# The most points a sweep may have.
MAX_POINTS = 100000
# A YAML 1.2 number, which python3-yaml (YAML 1.1) reads as a string (1e-4).
NUMBER = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?")


class Spec:
    """A checked sweep file: the scene (absolute path), engine, seed (None
    when swept), overrides (set: key -> value), the swept keys, the points
    (values by key, in order), the LAMMPS and Slurm settings."""

    def __init__(self) -> None:
        self.path = self.text = self.scene = self.description = ""
        self.engine = "edmd"
        self.seed: int | None = 1
        self.set: dict[str, Any] = {}
        self.keys: list[str] = []
        self.points: list[dict[str, Any]] = []
        self.lammps: dict[str, Any] = {}
        self.slurm: dict[str, Any] = {}


def load_text(path: str, text: str) -> Any:
    """The sweep file's data: YAML when python3-yaml is there (refusing a key
    given twice), else JSON."""
    try:
        import yaml
    except ImportError:
        try:
            return json.loads(text)
        except ValueError as error:
            raise UsageError(f"{path}: not JSON ({error}); a YAML sweep file needs "
                             "python3-yaml (apt-get install python3-yaml)") from None

    class Loader(yaml.SafeLoader):
        pass

    # Numbers and dates stay words (read as numbers by numbers_as_numbers,
    # as YAML 1.2 has them): YAML 1.1 would make 1e-4 a word and a time
    # such as 1:30:00 a number of seconds.
    dropped = ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
               "tag:yaml.org,2002:timestamp")
    Loader.yaml_implicit_resolvers = {
        first: [(tag, rx) for tag, rx in resolvers if tag not in dropped]
        for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}

    def mapping(loader: Any, node: Any) -> dict[Any, Any]:
        out = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if key in out:
                raise UsageError(f"{path}: line {key_node.start_mark.line + 1}: key '{key}' "
                                 "given twice")
            out[key] = loader.construct_object(value_node, deep=True)
        return out

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, mapping)
    try:
        return yaml.load(text, Loader=Loader)
    except yaml.YAMLError as error:
        raise UsageError(f"{path}: not YAML: {error}") from None


def numbers_as_numbers(value: Any) -> Any:
    """YAML 1.2 numbers that YAML 1.1 left as strings (1e-4) as numbers, as
    annulus-edmd's YAML reads them."""
    if isinstance(value, str) and NUMBER.fullmatch(value):
        return float(value) if re.search(r"[.eE]", value) else int(value)
    if isinstance(value, dict):
        return {k: numbers_as_numbers(v) for k, v in value.items()}
    if isinstance(value, list):
        return [numbers_as_numbers(v) for v in value]
    return value


def whole(value: Any, where: str, low: int = 0) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not float(value).is_integer() or value < low:
        raise UsageError(f"{where} must be a whole number >= {low} (got {value_text(value)})")
    return int(value)


def positive(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not math.isfinite(value) or value <= 0:
        raise UsageError(f"{where} must be a number > 0 (got {value_text(value)})")
    return float(value)


def check_value(value: Any, where: str) -> Any:
    """A scene value: a number (finite), a word, a list or a mapping of them."""
    if value is None:
        raise UsageError(f"{where} has no value")
    if isinstance(value, float) and not math.isfinite(value):
        raise UsageError(f"{where} must be a finite number (got {value})")
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str):
                raise UsageError(f"{where}: the key {k!r} is not a word")
            check_value(v, f"{where}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            check_value(v, f"{where}[{i}]")
    elif not isinstance(value, (bool, int, float, str)):
        raise UsageError(f"{where}: {value!r} is not a number, a word, a list or a mapping")
    yaml_text(value)
    return value


def check_key(key: Any, where: str, reserved: tuple[str, ...]) -> str:
    """A scene key as annulus-edmd --set takes it: a dotted path of words."""
    if not isinstance(key, str) or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*"
                                                    r"(\.[A-Za-z_][A-Za-z0-9_]*)*", key):
        raise UsageError(f"{where}: '{key}' is not a scene key (a dotted path of words, e.g. "
                         "restitution.outer or drive.amplitude)")
    if key in reserved:
        raise UsageError(f"{where}: {key}: the sweep sets this key itself (outputs: in each "
                         "point's directory; the seed: the file's 'seed' or a swept 'seed')")
    return key


def range_values(spec: dict[str, Any], where: str) -> list[Any]:
    """{from, to, count [, scale: log]} or {from, to, step}, optionally with a
    unit: the values (whole numbers when from, to and step are)."""
    unknown = sorted(set(spec) - set(RANGE_KEYS))
    if unknown:
        raise UsageError(f"{where}: unknown key {unknown[0]} of a range (known: "
                         f"{', '.join(RANGE_KEYS)}; a list of values is [a, b, c])")
    for k in ("from", "to"):
        if k not in spec or isinstance(spec[k], bool) or not isinstance(spec[k], (int, float)) \
                or not math.isfinite(spec[k]):
            raise UsageError(f"{where}: a range needs numbers 'from' and 'to' (got "
                             f"{k}: {value_text(spec.get(k))})")
    lo, hi = spec["from"], spec["to"]
    if ("count" in spec) == ("step" in spec):
        raise UsageError(f"{where}: a range needs either 'count' or 'step'")
    if hi < lo:
        raise UsageError(f"{where}: a range needs to >= from (got from {lo}, to {hi})")
    scale = spec.get("scale", "linear")
    if scale not in ("linear", "log"):
        raise UsageError(f"{where}: scale must be linear or log (got {value_text(scale)})")
    if "step" in spec:
        if scale == "log":
            raise UsageError(f"{where}: scale log needs 'count', not 'step'")
        step = positive(spec["step"], f"{where}.step")
        count = int(math.floor((hi - lo) / step * (1 + 1e-12) + 1e-9)) + 1
        values = [lo + k * step for k in range(count)]
        integers = all(isinstance(x, int) for x in (lo, hi, spec["step"]))
    else:
        count = whole(spec["count"], f"{where}.count", 1)
        if count == 1 and lo != hi:
            raise UsageError(f"{where}: count 1 needs from = to")
        if scale == "log" and lo <= 0:
            raise UsageError(f"{where}: scale log needs from > 0")
        t = [k / (count - 1) if count > 1 else 0.0 for k in range(count)]
        values = ([lo * (hi / lo) ** x for x in t] if scale == "log" else
                  [lo + (hi - lo) * x for x in t])
        integers = isinstance(lo, int) and isinstance(hi, int)
    if count > MAX_POINTS:
        raise UsageError(f"{where}: {count} values (at most {MAX_POINTS})")
    values = [float(f"{v:.12g}") for v in values]
    if integers and all(v.is_integer() for v in values):
        values = [int(v) for v in values]
    unit = spec.get("unit")
    if unit is None:
        return values
    if not isinstance(unit, str) or not re.fullmatch(r"[A-Za-z_]+", unit):
        raise UsageError(f"{where}: unit must be a word such as sigma or periods (got "
                         f"{value_text(unit)})")
    return [{unit: v} for v in values]


def axis_values(key: str, axis: Any, where: str) -> list[Any]:
    """A grid axis: a list of values or a range; no value twice."""
    if isinstance(axis, dict):
        values = range_values(axis, where)
    elif isinstance(axis, list) and axis:
        values = [check_value(v, f"{where}[{i}]") for i, v in enumerate(axis)]
    else:
        raise UsageError(f"{where}: the values of {key} must be a non-empty list [a, b, ...] "
                         f"or a range {{from: A, to: B, count: N}} (got {value_text(axis)})")
    seen: dict[str, int] = {}
    for i, v in enumerate(values):
        if canonical(v) in seen:
            raise UsageError(f"{where}: the value {value_text(v)} is given twice")
        seen[canonical(v)] = i
    return values


def sweep_points(data: dict[str, Any], path: str, reserved: tuple[str, ...]) -> \
        tuple[list[str], list[dict[str, Any]]]:
    """The swept keys and the points: the grid's product, then the explicit
    points (each giving every swept key)."""
    grid, explicit = data.get("grid", {}), data.get("points", [])
    if not isinstance(grid, dict):
        raise UsageError(f"{path}: grid must be a mapping of scene keys to their values")
    if not isinstance(explicit, list):
        raise UsageError(f"{path}: points must be a list of mappings of scene keys to values")
    keys = [check_key(k, f"{path}: grid", reserved) for k in grid]
    axes = [axis_values(k, grid[k], f"{path}: grid.{k}") for k in keys]
    points = [dict(zip(keys, combo)) for combo in itertools.product(*axes)] if keys else []
    for i, p in enumerate(explicit):
        where = f"{path}: points[{i}]"
        if not isinstance(p, dict) or not p:
            raise UsageError(f"{where} must be a mapping of scene keys to values")
        names = [check_key(k, where, reserved) for k in p]
        if not keys:
            keys = names
        if sorted(names) != sorted(keys):
            raise UsageError(f"{where} gives {', '.join(names)}; every point gives the swept "
                             f"keys {', '.join(keys)}")
        points.append({k: check_value(p[k], f"{where}.{k}") for k in keys})
    if not points:
        raise UsageError(f"{path}: no point: give a grid (scene keys and their values) or "
                         "points")
    if len(points) > MAX_POINTS:
        raise UsageError(f"{path}: {len(points)} points (at most {MAX_POINTS})")
    seen = {}
    for i, p in enumerate(points):
        text = canonical(p)
        if text in seen:
            raise UsageError(f"{path}: the point {point_label(p)} is given twice")
        seen[text] = i
    return keys, points


def check_lammps(data: Any, path: str, engine: str) -> dict[str, Any]:
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise UsageError(f"{path}: lammps must be a mapping ({', '.join(LAMMPS_KEYS)})")
    if data and engine != "lammps":
        raise UsageError(f"{path}: lammps: only with engine lammps (got engine {engine})")
    unknown = sorted(set(data) - set(LAMMPS_KEYS))
    if unknown:
        raise UsageError(f"{path}: lammps: unknown key {unknown[0]} (known: "
                         f"{', '.join(LAMMPS_KEYS)})")
    out = dict(LAMMPS_DEFAULTS, **data)
    if out["law"] not in ("hooke", "hertz"):
        raise UsageError(f"{path}: lammps.law must be hooke or hertz (got "
                         f"{value_text(out['law'])})")
    for k in ("contact_time", "steps_per_contact"):
        out[k] = positive(out[k], f"{path}: lammps.{k}")
    out["ranks"] = whole(out["ranks"], f"{path}: lammps.ranks", 1)
    if not isinstance(out["mpirun"], str) or not out["mpirun"].split():
        raise UsageError(f"{path}: lammps.mpirun must be a command line such as "
                         "'mpirun -np {ranks}'")
    return out


def check_slurm(data: Any, path: str) -> dict[str, Any]:
    """The sbatch settings: words, whole numbers, a list of extra options."""
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise UsageError(f"{path}: slurm must be a mapping ({', '.join(SLURM_KEYS)})")
    unknown = sorted(set(data) - set(SLURM_KEYS))
    if unknown:
        raise UsageError(f"{path}: slurm: unknown key {unknown[0]} (known: "
                         f"{', '.join(SLURM_KEYS)}; other sbatch options go in 'options')")
    out = dict(data)
    for k in ("partition", "account", "qos", "time", "mem", "job_name"):
        if k in out:
            if isinstance(out[k], (bool, dict, list)) or out[k] is None or \
                    not re.fullmatch(r"[^\s'\"]+", str(out[k])):
                raise UsageError(f"{path}: slurm.{k} must be one word (got "
                                 f"{value_text(out[k])})")
            out[k] = str(out[k])
    for k, low in (("cpus_per_task", 1), ("ntasks", 1), ("throttle", 1), ("max_array", 1)):
        if k in out:
            out[k] = whole(out[k], f"{path}: slurm.{k}", low)
    if "table_job" in out and not isinstance(out["table_job"], bool):
        raise UsageError(f"{path}: slurm.table_job must be true or false")
    options = out.get("options", [])
    if not isinstance(options, list) or not all(isinstance(o, str) and o.startswith("-")
                                                for o in options):
        raise UsageError(f"{path}: slurm.options must be a list of sbatch options such as "
                         "['--constraint=haswell', '--mail-type=END']")
    return out


def read_spec(path: str) -> Spec:
    """The checked sweep file (not yet checked against the engine)."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as error:
        raise UsageError(f"cannot read the sweep file {path}: {error.strerror}") from None
    data = numbers_as_numbers(load_text(path, text))
    if not isinstance(data, dict):
        raise UsageError(f"{path}: a sweep file is a mapping of {', '.join(TOP_KEYS)}")
    unknown = [k for k in data if k not in TOP_KEYS]
    if unknown:
        raise UsageError(f"{path}: unknown key {unknown[0]} (known: {', '.join(TOP_KEYS)})")
    spec = Spec()
    spec.path, spec.text = os.path.abspath(path), text
    spec.description = str(data.get("description", ""))
    scene = data.get("scene")
    if not isinstance(scene, str) or not scene:
        raise UsageError(f"{path}: scene: the scene file of annulus-edmd is missing (a path "
                         "relative to the sweep file)")
    spec.scene = os.path.normpath(os.path.join(os.path.dirname(spec.path), scene))
    if not os.path.isfile(spec.scene):
        raise UsageError(f"{path}: scene: no scene file {spec.scene}")
    spec.engine = data.get("engine", "edmd")
    if spec.engine not in ("edmd", "lammps"):
        raise UsageError(f"{path}: engine must be edmd or lammps (got "
                         f"{value_text(spec.engine)})")
    fixed = data.get("set", {}) or {}
    if not isinstance(fixed, dict):
        raise UsageError(f"{path}: set must be a mapping of scene keys to values")
    reserved = OUTPUT_KEYS + ("seed",)
    spec.set = {check_key(k, f"{path}: set", reserved): check_value(v, f"{path}: set.{k}")
                for k, v in fixed.items()}
    spec.keys, spec.points = sweep_points(data, path, OUTPUT_KEYS)
    both = [k for k in spec.keys if k in spec.set]
    if both:
        raise UsageError(f"{path}: {both[0]} is both swept and in set")
    if "seed" in spec.keys:
        if "seed" in data:
            raise UsageError(f"{path}: seed is swept: give no fixed seed")
        for p in spec.points:
            p["seed"] = whole(p["seed"], f"{path}: the swept seed")
        spec.seed = None
    else:
        spec.seed = whole(data.get("seed", 1), f"{path}: seed")
    spec.lammps = check_lammps(data.get("lammps"), path, spec.engine)
    spec.slurm = check_slurm(data.get("slurm"), path)
    return spec


def point_label(values: dict[str, Any]) -> str:
    return " ".join(f"{k}={value_text(v)}" for k, v in values.items())


def short_keys(keys: list[str]) -> dict[str, str]:
    """Each key by its last word, or the whole key when two share one."""
    last = [k.rsplit(".", 1)[-1] for k in keys]
    return {k: (s if last.count(s) == 1 else k.replace(".", "-")) for k, s in zip(keys, last)}


def name_part(value: Any) -> str:
    if isinstance(value, dict) and len(value) == 1:
        (unit, x), = value.items()
        return name_part(x) + str(unit)
    if isinstance(value, float):
        return f"{value:g}" if float(f"{value:g}") == value else repr(value)
    return re.sub(r"[^A-Za-z0-9.+-]+", "-", value_text(value)).strip("-") or "-"


def point_names(keys: list[str], points: list[dict[str, Any]]) -> list[str]:
    """A directory name per point from its values (inner0.2_outer0.6): the
    same values give the same name in any grid; a long name ends in a hash."""
    short = short_keys(keys)
    names = []
    for p in points:
        name = "_".join(short[k] + name_part(p[k]) for k in keys)
        if len(name) > 80:
            digest = hashlib.sha256(canonical(p).encode()).hexdigest()[:10]
            name = name[:60] + "-" + digest
        names.append(name)
    seen: dict[str, int] = {}
    for i, name in enumerate(names):
        if name in seen:
            raise UsageError(f"the points {point_label(points[seen[name]])} and "
                             f"{point_label(points[i])} get the same directory name {name}")
        seen[name] = i
    return names
