"""The outputs of tools/annulus-sweep (docs/annulus_sweep.rst): the results
table DIR/results.txt (one row per done point), DIR/results.json (strict
JSON) and the figure DIR/results.png for a one- or two-key sweep (the phase
diagram of annulus-phase-map when the keys are restitution.inner and
restitution.outer).
"""
from __future__ import annotations

import argparse
import json
import math
import os
from typing import Any

from . import phase_map
from .crosscheck import BUDGET_TERMS
from .crosscheck import finite_or_none
from .sweep_run import Point, Result, value_text, write_atomically

PROG = "annulus-sweep"
# The columns after the swept keys; P_<term>: mean power over the averaging
# window (W) and its standard error.
POWER_COLUMNS = tuple(c for t in BUDGET_TERMS for c in (f"P_{t}", f"P_{t}_err"))
COLUMNS = ("class", "order", "order_err", "strength", "error", "upflow_r", "inner_wall",
           "outer_wall", "cells", "eddies") + POWER_COLUMNS + (
    "samples", "blocks", "averaging", "cpu_s", "wall_s")
PHASE_KEYS = ["restitution.inner", "restitution.outer"]
number = phase_map.number


def power_cells(result: Result) -> list[str]:
    power = result.get("power", {})
    cells = []
    for term in BUDGET_TERMS:
        mean, error = (power.get(term) or [None, None])[:2]
        cells += [number(mean), number(error, 4)]
    return cells


def row(keys: list[str], result: Result) -> str:
    values = result["values"]
    cells = [value_text(values[k]) for k in keys] + [
        result["class"], number(result["order"], 4), number(result["order_error"], 3),
        number(result["strength"]), number(result["error"], 4), number(result["upflow_r"], 4),
        result["inner_wall"]["verdict"], result["outer_wall"]["verdict"], str(result["cells"]),
        str(result["eddies"])] + power_cells(result) + [
        str(result["samples"]), str(result["blocks"]), number(result["averaging"]),
        f"{result['cpu_s']:.2f}", f"{result['wall_s']:.2f}"]
    return " ".join(cells)


def header(plan: dict[str, Any], geometry: dict[str, Any], missing: list[str]) -> list[str]:
    engine = plan["engine"]
    if engine == "lammps":
        m = plan["lammps"]
        engine += (f" ({m['law']}, contact time {m['contact_time']:g} s, "
                   f"{m['steps_per_contact']:g} steps per contact)")
    seed = "swept" if plan["seed"] is None else plan["seed"]
    powers = [text for text in [geometry.get("power_missing")] if text]
    return [f"# {PROG}: {os.path.basename(plan['sweep_file'])}, scene "
            f"{os.path.basename(plan['scene'])}, engine {engine}, seed {seed}",
            f"# overrides: {' '.join(plan['set']) if plan['set'] else 'none'}",
            f"# swept: {' '.join(plan['keys'])} ({len(plan['points'])} points)",
            f"# N {geometry['grains']} R_i/R_o {number(geometry['ratio'])}; units of strength "
            f"and psi: {geometry['units']}",
            f"# class, order, strength from each field file's '# rolls' line (criterion: "
            f"{geometry['criterion']})",
            "# order, order_err: the inner wall's share of the walls' down-flux (0 clockwise, "
            "1 counterclockwise); strength, error: the signed roll strength; upflow_r: the "
            "up-flow radius; inner_wall, outer_wall: the walls' verdicts; cells, eddies: the "
            "cells listed and the eddies among them",
            "# P_work: the base's work, P_base, P_inner, P_outer, P_lid, P_grain: the "
            "dissipation, as mean power over the averaging window (W) with its standard "
            "error (nan: no log row at an end of the window)" + (
                f"; {powers[0]}" if powers else ""),
            "# samples, blocks: of the field file; averaging: the window, s; cpu_s, wall_s: "
            "run time of the point",
            f"# missing: {' '.join(missing) if missing else 'none'}",
            "# columns: " + " ".join(plan["keys"]) + " " + " ".join(COLUMNS)]


def write_table(path: str, plan: dict[str, Any], results: list[Result], missing: list[str],
                geometry: dict[str, Any]) -> None:
    lines = header(plan, geometry, missing) + [row(plan["keys"], r) for r in results]
    write_atomically(path, "\n".join(lines) + "\n")


def write_results_json(path: str, plan: dict[str, Any], sign: dict[str, Any],
                       results: list[Result], missing: list[str]) -> None:
    points = [{k: v for k, v in r.items() if k != "signature"} for r in results]
    data = {"tool": PROG, "sweep": sign, "keys": plan["keys"], "columns": list(COLUMNS),
            "points": points, "missing": missing}
    write_atomically(path, json.dumps(finite_or_none(data), indent=1, allow_nan=False) + "\n")


def numeric(value: Any) -> float | None:
    """A value as a number for a plot axis: a number, or {unit: number}."""
    if isinstance(value, dict) and len(value) == 1:
        value = next(iter(value.values()))
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)


def axis(key: str, values: list[Any]) -> tuple[list[float], str, list[str] | None]:
    """Positions on a plot axis, its label and (for values that are not
    numbers) the tick labels."""
    numbers = [numeric(v) for v in values]
    units = {next(iter(v)) for v in values if isinstance(v, dict) and len(v) == 1}
    label = key + (f" ({units.pop()})" if len(units) == 1 else "")
    if all(x is not None for x in numbers):
        return [float(x) for x in numbers], label, None
    texts = sorted({value_text(v) for v in values})
    return [float(texts.index(value_text(v))) for v in values], label, texts


def draw_one(path: str, plan: dict[str, Any], results: list[Result]) -> None:
    """A one-key sweep: order parameter and strength against the key."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    key = plan["keys"][0]
    x, label, ticks = axis(key, [r["values"][key] for r in results])
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 7.0),
                                      layout="constrained")
    for name in phase_map.CLASSES:
        pick = [(xi, r) for xi, r in zip(x, results) if r["class"] == name]
        marker, text = phase_map.MARKERS[name]
        if not pick:
            continue
        face = "none" if name == "unclear" else "C0"
        for ax, value, error in ((top, "order", "order_error"), (bottom, "strength", "error")):
            ax.errorbar([p[0] for p in pick], [p[1][value] for p in pick],
                        yerr=[p[1][error] if math.isfinite(p[1][error]) else 0 for p in pick],
                        fmt=marker, mfc=face, mec="k", ecolor="0.4", capsize=3, ms=8,
                        label=f"{text}: {len(pick)}" if ax is top else None)
    top.set_ylabel("order parameter\n(0 clockwise, 1 counterclockwise)")
    top.set_ylim(-0.1, 1.1)
    bottom.set_ylabel("roll strength (> 0 clockwise)")
    bottom.axhline(0.0, color="0.5", lw=0.8)
    bottom.set_xlabel(label)
    if ticks is not None:
        bottom.set_xticks(range(len(ticks)), ticks)
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
    top.legend(fontsize=8, loc="best")
    top.set_title(title(plan, results, ""), fontsize=10)
    save(fig, path)


def draw_two(path: str, plan: dict[str, Any], results: list[Result]) -> None:
    """A two-key sweep: a map of the classes (markers) and the order
    parameter (colour) over the two keys."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    kx, ky = plan["keys"]
    x, xlabel, xticks = axis(kx, [r["values"][kx] for r in results])
    y, ylabel, yticks = axis(ky, [r["values"][ky] for r in results])
    cmap, norm = plt.get_cmap(phase_map.ORDER_COLOURS), Normalize(0.0, 1.0)
    fig, ax = plt.subplots(figsize=(8.0, 6.8), layout="constrained")
    for name in phase_map.CLASSES:
        marker, text = phase_map.MARKERS[name]
        pick = [(xi, yi, r) for xi, yi, r in zip(x, y, results) if r["class"] == name]
        for xi, yi, r in pick:
            colour = cmap(norm(r["order"])) if math.isfinite(r["order"]) else "0.6"
            ax.scatter([xi], [yi], marker=marker, s=130, zorder=5, edgecolors="k",
                       facecolors=["none" if name == "unclear" else colour])
            if math.isfinite(r["order"]):
                ax.annotate(f"{r['order']:.2f}", (xi, yi), xytext=(0, 10), ha="center",
                            textcoords="offset points", fontsize=7, color="0.25")
        ax.scatter([], [], marker=marker, s=90, edgecolors="k", label=f"{text}: {len(pick)}",
                   facecolors="none" if name == "unclear" else "0.8")
    fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.8,
                 label="order parameter (0 clockwise, 1 counterclockwise; grey: no value)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if xticks is not None:
        ax.set_xticks(range(len(xticks)), xticks)
    if yticks is not None:
        ax.set_yticks(range(len(yticks)), yticks)
    ax.margins(0.12)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8, frameon=False)
    ax.set_title(title(plan, results, "; numbers: order parameter"), fontsize=10)
    save(fig, path)


def title(plan: dict[str, Any], results: list[Result], note: str) -> str:
    geometry = phase_map.geometry_of(results)
    engine = ("hard spheres (annulus-edmd)" if plan["engine"] == "edmd" else
              f"soft spheres (LAMMPS, {plan['lammps']['law']})")
    spans = sorted({number(r["averaging"], 4) for r in results})
    span = spans[0] if len(spans) == 1 else f"{spans[0]} to {spans[-1]}"
    return (f"{os.path.basename(plan['sweep_file'])}: {os.path.basename(plan['scene'])}, "
            f"N = {geometry['grains']}\n{engine}; {span} s of averaging per point{note}")


def save(fig: Any, path: str) -> None:
    import matplotlib.pyplot as plt
    fig.savefig(path + f".part{os.getpid()}.png", dpi=130, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + f".part{os.getpid()}.png", path)


def draw_phase_map(path: str, plan: dict[str, Any], results: list[Result]) -> None:
    """restitution.inner x restitution.outer: the figure of annulus-phase-map."""
    inner, outer = (sorted({r["values"][k] for r in results}) for k in PHASE_KEYS)
    lammps = plan["lammps"]
    args = argparse.Namespace(inner_values=inner, outer_values=outer, engine=plan["engine"],
                              law=lammps.get("law"), contact_time=lammps.get("contact_time"),
                              scene=plan["scene"], blocks=None)
    adapted = [dict(r, e_iw=r["values"][PHASE_KEYS[0]], e_ow=r["values"][PHASE_KEYS[1]])
               for r in results]
    phase_map.draw(path, args, adapted, phase_map.geometry_of(adapted))


def figure(path: str, plan: dict[str, Any], results: list[Result]) -> str | None:
    """The figure of a one- or two-key sweep; None when there is none."""
    keys = plan["keys"]
    if not results or len(keys) > 2:
        return None
    if sorted(keys) == sorted(PHASE_KEYS) and all(
            numeric(r["values"][k]) is not None and not isinstance(r["values"][k], dict)
            for r in results for k in keys):
        draw_phase_map(path, plan, results)
    elif len(keys) == 1:
        draw_one(path, plan, results)
    else:
        draw_two(path, plan, results)
    return path


def write_outputs(out: str, plan: dict[str, Any], sign: dict[str, Any],
                  points: list[Point]) -> str:
    """DIR/results.txt, DIR/results.json and DIR/results.png from the done
    points; what was written."""
    results = [p.result for p in points if p.result is not None]
    missing = [p.name for p in points if p.result is None]
    geometry = phase_map.geometry_of(results)
    reasons = sorted({r["power"]["missing"] for r in results
                      if r.get("power", {}).get("missing")})
    if reasons:
        geometry["power_missing"] = "no power at some points: " + reasons[0]
    table = os.path.join(out, "results.txt")
    write_table(table, plan, results, missing, geometry)
    write_results_json(os.path.join(out, "results.json"), plan, sign, results, missing)
    drawn = figure(os.path.join(out, "results.png"), plan, results)
    return f"table {table}, results.json" + (", figure results.png" if drawn else "")
