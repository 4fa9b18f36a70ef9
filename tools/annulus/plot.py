"""annulus-plot: figures of the field files of fix annulus/ave (tools/annulus-plot
runs main()).

Reads FILE (one row per (r, z) bin) and, when present, FILE.z (profiles
against height: eta(z) and the walls' down-flux), FILE.r (radial temperature
profiles over a height band), FILE.rolls (the roll series, one row per
block) and FILE.modes (azimuthal modes), as written by USER-ANNULUS
(src/USER-ANNULUS/annulus_field_file.cpp, format 2), and draws PNG figures:

  <prefix>-eta-z.png          eta(z) on linear and log axes, with error bars
  <prefix>-map-eta.png        eta in the (r, z) plane
  <prefix>-map-T2_z.png ...   T_z and T_x in the (r, z) plane (second moment
                              and/or fluctuation form, see --temperature)
  <prefix>-band.png           radial T_x, T_z profiles over the height band
  <prefix>-flow.png           (v_r, v_z) vectors, stream-function contours,
                              the listed cells, the wall bands, the bulk rows
                              and the roll classification
  <prefix>-walls.png          the two walls' down-flux against z on the bulk
                              rows, with each row's state (from FILE.z)
  <prefix>-rolls.png          the roll series per block: psi at the extremes,
                              the walls' down-flux, the order parameter
                              (only with FILE.rolls)
  <prefix>-modes.png          azimuthal mode spectrum (only with FILE.modes)

With --compare FILE2 (a second field file on the same grid, e.g. the
hard-sphere run of the same scene) it draws the two side by side instead
(prefix "compare" by default): <prefix>-profiles.png (eta(z) linear and log,
T_z(z), T_x(z)), <prefix>-band.png, <prefix>-maps.png (eta, T_z, T_x, one
colour range per column) and <prefix>-flow.png (one psi range, one arrow
scale).

Columns are found by name from the '# columns:' header line; every header
line is parsed into FieldFile.meta (see HEADER_LINES). Bins with reliable = 0
(and non-finite values) are masked. Conventions: r increases to the right
(inner wall on the left), z up. See docs/annulus_plot.rst.

Only the standard library, numpy and matplotlib (Agg backend) are used.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

from .fields import CELL_KINDS, DataSet, InputError

if TYPE_CHECKING:
    import numpy as np
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

PROG = "annulus-plot"
# The path of a figure's PNG from the end of its name ("flow", "band", ...).
Namer = Callable[[str], str]


# --------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------

# Column prefix and name of each temperature form (annulus_fields.h).
TEMPERATURE_FORMS = {
    "second": ("T2", "second moment"),
    "fluctuation": ("Tf", "fluctuation"),
}


def nice_number(x: float) -> float:
    """1, 2 or 5 times a power of ten, close to x > 0."""
    exponent = math.floor(math.log10(x))
    mantissa = x / 10 ** exponent
    step = 1 if mantissa < 1.5 else 2 if mantissa < 3.5 else 5 if mantissa < 7.5 else 10
    return step * 10 ** exponent


def shade_unreliable(ax: Axes, ds: DataSet, label: bool = True) -> bool:
    """Grey hatched rectangles over the masked bins."""
    from matplotlib.patches import Rectangle
    import numpy as np
    first = True
    for iz, ir in zip(*np.nonzero(~ds.reliable)):
        ax.add_patch(Rectangle((ds.r_edges[ir], ds.z_edges[iz]), ds.dr, ds.dz,
                               facecolor="0.85", edgecolor="0.6", hatch="///", linewidth=0.0,
                               zorder=3, label="unreliable (masked)" if first and label else None))
        first = False
    return not first


def map_figsize(ds: DataSet, width: float, margin: float) -> tuple[float, float]:
    """A figure whose (r, z) axes, drawn to scale, fill about 5 inches of its width."""
    ratio = (ds.z_hi - ds.z_lo) / (ds.r_hi - ds.r_lo)
    return (width, margin + 5.0 * min(3.0, max(0.25, ratio)))


def frame(ax: Axes, ds: DataSet) -> None:
    ax.set_xlim(ds.r_lo, ds.r_hi)
    ax.set_ylim(ds.z_lo, ds.z_hi)
    ax.set_aspect("equal")
    ax.set_xlabel(ds.label("length", "r") + "   (inner wall left)")
    ax.set_ylabel(ds.label("length", "z"))


def finish(fig: Figure, path: str, written: list[str], dpi: int) -> None:
    fig.savefig(path, dpi=dpi, bbox_inches="tight", pad_inches=0.15)
    import matplotlib.pyplot as plt
    plt.close(fig)
    written.append(path)


def figure_eta_z(ds: DataSet, out: Namer, written: list[str], dpi: int) -> None:
    import matplotlib.pyplot as plt
    import numpy as np
    d = ds.z_profile.data
    z, eta, err = d["z"], d["eta"], d["eta_err"]
    # A row is drawn as data when at least one of its bins is reliable.
    row_ok = ds.reliable.any(axis=1)
    fig, axes = plt.subplots(1, 2, figsize=(10, 5.5), sharey=True, layout="constrained")
    band = ds.r_profile.meta["band"] if ds.r_profile is not None else None
    for ax, log in zip(axes, (False, True)):
        drawable = np.isfinite(eta) & ((eta > 0) if log else np.ones_like(row_ok))
        good = row_ok & drawable
        weak = ~row_ok & drawable
        e = np.where(np.isfinite(err), err, 0.0)
        lower = np.minimum(e, 0.999 * eta) if log else e
        ax.errorbar(eta[good], z[good], xerr=[lower[good], e[good]], fmt="o-", ms=3.5,
                    color="C0", ecolor="C0", elinewidth=1, capsize=2, label=r"$\eta(z)$")
        if weak.any():
            ax.plot(eta[weak], z[weak], "o", ms=3.5, mfc="none", color="0.6",
                    label="rows without a reliable bin")
        if band is not None:
            ax.axhspan(band[0], band[1], color="C1", alpha=0.12, lw=0,
                       label="height band of the T profiles")
        if log:
            ax.set_xscale("log")
            ax.set_title(r"$\eta(z)$, log axis")
        else:
            ax.set_xlim(left=0.0)
            ax.set_title(r"$\eta(z)$, linear axis")
        ax.set_xlabel(ds.label("eta"))
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel(ds.label("length", "z"))
    axes[0].set_ylim(ds.z_lo, ds.z_hi)
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle("packing fraction over the cross-section\n" + ds.subtitle(), fontsize=10)
    finish(fig, out("eta-z"), written, dpi)


def paint_map(fig: Figure, ax: Axes, ds: DataSet, values: np.ma.MaskedArray, label: str, cmap: str,
              style: str, limits: tuple[float, float] | None = None) -> None:
    """Colours a masked (nz, nr) field on ax, with its colour bar; limits =
    (lo, hi) gives a common colour range (the side-by-side figures)."""
    import matplotlib.pyplot as plt
    import numpy as np
    shown = values.compressed()
    if shown.size == 0:
        ax.text(0.5, 0.5, "no reliable bins", ha="center", va="center", transform=ax.transAxes)
    else:
        lo, hi = limits if limits is not None else (float(shown.min()), float(shown.max()))
        if hi <= lo:
            hi = lo + (abs(lo) if lo != 0 else 1.0) * 1e-6
        levels = np.linspace(lo, hi, 15)
        if style == "cells" or ds.nr < 2 or ds.nz < 2:    # contours need 2 x 2 points
            image = ax.pcolormesh(ds.r_edges, ds.z_edges, values, cmap=cmap, vmin=lo, vmax=hi,
                                  shading="flat")
        else:
            # The bins underneath, coloured by the same levels, show the half
            # bins at the edges and isolated bins that the contours miss.
            from matplotlib.colors import BoundaryNorm
            norm = BoundaryNorm(levels, plt.get_cmap(cmap).N)
            clipped = np.ma.clip(values, lo, hi)
            ax.pcolormesh(ds.r_edges, ds.z_edges, clipped, cmap=cmap, norm=norm, shading="flat")
            image = ax.contourf(ds.r_centres, ds.z_centres, clipped, levels=levels, cmap=cmap,
                                norm=norm, extend="neither")
            if np.count_nonzero(~values.mask) > 3:
                ax.contour(ds.r_centres, ds.z_centres, clipped, levels=levels[1:-1:2],
                           colors="k", linewidths=0.4, alpha=0.6)
        fig.colorbar(image, ax=ax, label=label, shrink=0.9)
    if shade_unreliable(ax, ds):
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    frame(ax, ds)


def draw_map(ds: DataSet, values: np.ma.MaskedArray, title: str, label: str, cmap: str, path: str,
             written: list[str], dpi: int, style: str) -> None:
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=map_figsize(ds, 7.5, 1.6), layout="constrained")
    paint_map(fig, ax, ds, values, label, cmap, style)
    ax.set_title(title + "\n" + ds.subtitle(), fontsize=10)
    finish(fig, path, written, dpi)


def figure_maps(ds: DataSet, out: Namer, written: list[str], dpi: int, forms: Sequence[str],
                style: str) -> None:
    draw_map(ds, ds.masked("eta"), r"packing fraction $\eta$ (time average)",
             ds.label("eta"), "viridis", out("map-eta"), written, dpi, style)
    for form in forms:
        prefix, name = TEMPERATURE_FORMS[form]
        for comp in ("z", "x"):
            column = f"{prefix}_{comp}"
            symbol = f"T_{comp}" + ("^*" if ds.units["reduced"] else "")
            title = f"${symbol}$, {name} form ({column})"
            label = ds.label("temperature", f"T_{comp}")
            draw_map(ds, ds.masked(column), title, label, "inferno",
                     out(f"map-{column}"), written, dpi, style)


def figure_band(ds: DataSet, out: Namer, written: list[str], dpi: int,
                forms: Sequence[str]) -> None:
    import matplotlib.pyplot as plt
    import numpy as np
    d = ds.r_profile.data
    band = ds.r_profile.meta["band"]
    r = d["r"]
    # A radial point is drawn when at least one bin of its column inside the
    # band is reliable (the profile is a count-weighted mean of those bins).
    in_band = (ds.z_centres >= band[0]) & (ds.z_centres <= band[1])
    column_ok = (ds.reliable & in_band[:, None]).any(axis=0)
    fig, ax = plt.subplots(figsize=(7.5, 5), layout="constrained")
    styles = {"second": ("-", "o"), "fluctuation": ("--", "s")}
    colours = {"x": "C0", "z": "C3"}
    masked = 0
    for form in forms:
        prefix, name = TEMPERATURE_FORMS[form]
        line, marker = styles[form]
        for comp in ("x", "z"):
            v, e = d[f"{prefix}_{comp}"], d[f"{prefix}_{comp}_err"]
            ok = column_ok & np.isfinite(v)
            masked = max(masked, int(np.count_nonzero(~ok)))
            ax.errorbar(r[ok], v[ok], yerr=np.where(np.isfinite(e), e, 0.0)[ok], fmt=marker,
                        ls=line, ms=4, color=colours[comp], capsize=2, elinewidth=1,
                        mfc=colours[comp] if form == "second" else "none",
                        label=f"$T_{comp}$, {name} ({prefix}_{comp})")
    ax.set_xlim(ds.r_lo, ds.r_hi)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel(ds.label("length", "r") + "   (inner wall left)")
    ax.set_ylabel(ds.label("temperature", "T"))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=9)
    zl = ds.label("length", "z").split(" [")[0].strip("$")
    note = f"; {masked} radial bins masked (no reliable bin in the band)" if masked else ""
    ax.set_title(f"radial temperature profiles over the band "
                 f"{band[0]:g} $\\leq {zl} \\leq$ {band[1]:g}{note}\n{ds.subtitle()}",
                 fontsize=10)
    finish(fig, out("band"), written, dpi)


def plus_minus(value: float, error: float, digits: int = 3) -> str:
    """'value $\\pm$ error' for a title or label; the value alone when the
    error is not finite (fewer than 2 blocks)."""
    text = "nan" if not math.isfinite(value) else f"{value:.{digits}g}"
    return text + (f" $\\pm$ {error:.2g}" if math.isfinite(error) else "")


def wall_summary(meta: dict[str, Any], narrow: bool = False) -> str:
    """'inner wall carries (13/13 bulk rows down, confidence 100%), outer wall ...'
    (narrow: '... (13/13 down), ...')."""
    parts = []
    for side in ("inner", "outer"):
        w = meta[f"{side}_wall"]
        counts = (f"{w['down']}/{w['rows']} down" if narrow else
                  f"{w['down']}/{w['rows']} bulk rows down, confidence "
                  f"{confidence_text(w['confidence'])}")
        parts.append(f"{side} wall {w['verdict']} ({counts})")
    return ", ".join(parts)


def cell_summary(meta: dict[str, Any]) -> str:
    """'2 cells listed: 1 roll, 1 eddy' (the kinds present)."""
    counts = meta["cell_counts"]
    if counts["count"] == 0:
        return "no cell listed"
    kinds = ", ".join(f"{counts[k]} {k}" + ("" if counts[k] == 1 else "s")
                      for k in CELL_KINDS if counts[k])
    return f"{counts['count']} " + ("cell" if counts["count"] == 1 else "cells") \
        + f" listed: {kinds}"


def roll_title(ds: DataSet, narrow: bool = False) -> str:
    """The class with the order parameter and the strength, the walls'
    verdicts and the cells, and the restitutions with Eq. 5: three lines, or
    four shorter ones (narrow, the side-by-side figure)."""
    meta = ds.bins.meta
    rolls = meta["rolls"]
    head = (f"rolls: {rolls['name']}, order parameter "
            f"{plus_minus(rolls['order'], rolls['order_error'])}")
    if meta["samples"]["blocks"] < 2:
        head += " (fewer than 2 complete blocks: no errors)"
    strength = ""
    if rolls["code"] != 0:
        weaker = " (weaker roll)" if rolls["code"] == 3 else ""
        strength = f"strength {plus_minus(rolls['strength'], rolls['strength_error'], 4)}{weaker}"
    walls, cells = wall_summary(meta, narrow), cell_summary(meta)
    if narrow:
        lines = [head, "; ".join(t for t in (strength, cells) if t), walls]
    else:
        lines = [", ".join(t for t in (head, strength) if t), f"{walls}; {cells}"]
    restitutions = meta.get("walls")
    if restitutions:
        lines.append(f"$e_{{iw}}$ = {restitutions['e_iw']:g}, $e_{{ow}}$ = "
                     f"{restitutions['e_ow']:g}; equal dissipation (Eq. 5) at $e_{{ow}}$ = "
                     f"{restitutions['e_ow_equal']:.4g}")
    return "\n".join(lines)


def edge_psi(ds: DataSet) -> np.ma.MaskedArray:
    """psi on the radial edges: 0 at r_lo, the file's psi at each bin's outer
    edge. An edge value is masked with its bin (the inner edge with bin 0)."""
    import numpy as np
    psi_bins = ds.grid_of("psi")
    psi = np.zeros((ds.nz, ds.nr + 1))
    psi[:, 1:] = psi_bins
    ok = np.zeros_like(psi, dtype=bool)
    ok[:, 1:] = ds.reliable & np.isfinite(psi_bins)
    ok[:, 0] = ds.reliable[:, 0]
    return np.ma.masked_where(~ok, psi)


def flow_vectors(ds: DataSet, vectors: str) -> tuple[tuple[str, str], str, str,
                                                   np.ma.MaskedArray, np.ma.MaskedArray]:
    """The arrows' columns, what they are, their unit, and the (nz, nr)
    arrays with NaN where a bin is masked."""
    if vectors == "flux":
        names, what = ("j_r", "j_z"), r"number flux $(j_r, j_z)$"
        unit = r"$\sigma^{-2}\sqrt{g/\sigma}$" if ds.units["reduced"] else "[1/(area time)]"
    else:
        names, what = ("v_r", "v_z"), r"mean velocity $(v_r, v_z)$"
        unit = r"$\sqrt{g\sigma}$" if ds.units["reduced"] else "[velocity]"
    for name in names:
        if name not in ds.bins.columns:
            raise InputError(f"{ds.path}: no column {name} (needed for --vectors {vectors})")
    return names, what, unit, ds.masked(names[0]), ds.masked(names[1])


def arrow_reference(ds: DataSet, vectors: str) -> float:
    """The 75th percentile of the arrows' lengths (0 without arrows)."""
    import numpy as np
    _, _, _, vr_m, vz_m = flow_vectors(ds, vectors)
    both = ~(np.ma.getmaskarray(vr_m) | np.ma.getmaskarray(vz_m))
    if not both.any():
        return 0.0
    return float(np.percentile(np.hypot(vr_m.filled(0.0)[both], vz_m.filled(0.0)[both]), 75))


# Marker and colour of a listed cell by its sense, face colour and size by
# its kind (psi > 0: clockwise).
CELL_MARKERS = {"clockwise": ("P", "firebrick"), "counterclockwise": ("X", "navy")}
KIND_FACES = {"roll": (None, 13), "eddy": ("lightgrey", 11), "cell": ("white", 10)}
LISTED_IN_LEGEND = 8


def mark_cells(ax: Axes, ds: DataSet) -> None:
    """Every listed cell at its extreme, with its number and kind beside it."""
    cells = ds.bins.meta["cells"]
    right = ds.r_hi - 0.2 * (ds.r_hi - ds.r_lo)
    for cell in cells:
        if not (math.isfinite(cell["r"]) and math.isfinite(cell["z"])):
            continue
        marker, colour = CELL_MARKERS[cell["sense"]]
        face, size = KIND_FACES[cell["kind"]]
        n = cell["number"]
        label = None
        if n <= LISTED_IN_LEGEND:
            label = (f"{n} {cell['sense']} {cell['kind']}: $\\psi$ = "
                     f"{plus_minus(cell['psi'], cell['error'])}, height share "
                     f"{cell['height_share']:.2f}")
        ax.plot(cell["r"], cell["z"], marker, ms=size, zorder=7, mfc=face or colour, mec=colour,
                mew=1.5, label=label)
        # The label on the side away from the nearer edge of the plot.
        left = cell["r"] > right
        ax.annotate(f"{n} {cell['kind']}", (cell["r"], cell["z"]),
                    xytext=(-8 if left else 8, 7), textcoords="offset points",
                    ha="right" if left else "left", fontsize=7.5, color=colour, zorder=8,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
    if len(cells) > LISTED_IN_LEGEND:
        ax.plot([], [], " ", label=f"... and {len(cells) - LISTED_IN_LEGEND} more cells "
                                   "(see the '# cell K:' header lines)")


def bulk_lines(ax: Axes, ds: DataSet, zorder: float = 2) -> None:
    """The bulk rows' lowest centre and the bulk's top as dotted lines."""
    rows = ds.bins.meta["roll_rows"]
    if rows["bulk_rows"] < 1:
        return
    heights = [z for z in (rows["bulk_z_lo"], rows["bulk_top"]) if math.isfinite(z)]
    for k, z in enumerate(heights):
        ax.axhline(z, color="darkmagenta", ls=":", lw=1.4, zorder=zorder, label=None if k else (
            f"bulk rows ({rows['bulk_rows']}): lowest centre z = {rows['bulk_z_lo']:.3g}, "
            f"top z = {rows['bulk_top']:.3g}"))


def mark_roll_regions(ax: Axes, ds: DataSet) -> None:
    """The edges of the two wall bands (dashed) and the bulk rows (dotted):
    the lowest bulk row's centre and the bulk's top."""
    meta = ds.bins.meta
    edges = [meta[f"{side}_wall"]["band_edge_r"] for side in ("inner", "outer")]
    edges = [r for r in edges if math.isfinite(r)]
    for k, r in enumerate(edges):
        ax.axvline(r, color="0.3", ls="--", lw=1.0, zorder=5, label=None if k else (
            f"wall bands' edges ({meta['criterion']['wall_band']:g} grain diameters): r = "
            + ", ".join(f"{e:.3g}" for e in edges)))
    bulk_lines(ax, ds, zorder=5)


def paint_flow(fig: Figure, ax: Axes, ds: DataSet, vectors: str, psi_top: float | None = None,
               reference: float | None = None, legend_columns: int = 2) -> str:
    """Draws psi and the arrows of ds on ax; psi_top and reference give a
    common psi colour range and arrow scale (the side-by-side figures).
    Returns what the arrows are."""
    import numpy as np
    psi = edge_psi(ds)
    if ds.nz < 2:
        ax.text(0.5, 0.02, r"one row only: no $\psi$ contours", ha="center", va="bottom",
                transform=ax.transAxes, fontsize=8)
    elif psi.count() > 0:
        values = psi.compressed()
        top = float(np.abs(values).max()) if psi_top is None else psi_top
        if top > 0:
            levels = np.linspace(-top, top, 21)
            shade = ax.contourf(ds.r_edges, ds.z_centres, np.ma.clip(psi, -top, top),
                                levels=levels, cmap="RdBu_r", alpha=0.45)
            fig.colorbar(shade, ax=ax, label=ds.label("psi") + r"   ($\psi > 0$: clockwise)",
                         shrink=0.8)
            up = levels[(levels > 1e-9 * top) & (levels < values.max())]
            down = levels[(levels < -1e-9 * top) & (levels > values.min())]
            if up.size:
                ax.contour(ds.r_edges, ds.z_centres, psi, levels=up, colors="firebrick",
                           linewidths=0.8, linestyles="solid")
            if down.size:
                ax.contour(ds.r_edges, ds.z_centres, psi, levels=down, colors="navy",
                           linewidths=0.8, linestyles="dashed")
    names, what, unit, vr_m, vz_m = flow_vectors(ds, vectors)
    both = ~(np.ma.getmaskarray(vr_m) | np.ma.getmaskarray(vz_m))
    vr, vz = vr_m.filled(np.nan), vz_m.filled(np.nan)
    R, Z = np.meshgrid(ds.r_centres, ds.z_centres)
    if both.any():
        u, w = vr[both], vz[both]
        speed = np.hypot(u, w)
        if reference is None:
            reference = float(np.percentile(speed, 75))
        if reference > 0:
            # The 75th percentile of the arrows is 0.8 bin long; arrows that
            # would be longer than 2 bins are drawn grey, clipped to 2 bins.
            cell = min(ds.dr, ds.dz)
            scale = reference / (0.8 * cell)
            limit = 2.0 * cell * scale
            long = speed > limit
            factor = np.where(long, limit / np.where(speed > 0, speed, 1.0), 1.0)
            common = dict(pivot="middle", zorder=4, width=0.0025, angles="xy", scale_units="xy",
                          scale=scale)
            quiver = ax.quiver(R[both][~long], Z[both][~long], u[~long], w[~long], color="k",
                               **common)
            if long.any():
                ax.quiver(R[both][long], Z[both][long], (u * factor)[long], (w * factor)[long],
                          color="0.5", label=f"clipped arrows ({int(long.sum())}, "
                          f"|{names[0][0]}| > {limit:.3g})", **common)
            key = nice_number(reference)
            ax.quiverkey(quiver, 0.97, -0.085, key, f"{key:g} {unit}", labelpos="W",
                         coordinates="axes", fontproperties={"size": 8})
    mark_cells(ax, ds)
    rolls = ds.bins.meta["rolls"]
    if math.isfinite(rolls["upflow_r"]):
        ax.axvline(rolls["upflow_r"], color="darkgreen", ls=":", lw=1.5, zorder=5,
                   label=f"largest up-flow, r = {rolls['upflow_r']:.3g}")
    mark_roll_regions(ax, ds)
    shade_unreliable(ax, ds)
    frame(ax, ds)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=legend_columns,
              fontsize=7.5, frameon=False)
    return what


def figure_flow(ds: DataSet, out: Namer, written: list[str], dpi: int, vectors: str) -> None:
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=map_figsize(ds, 8.5, 2.6), layout="constrained")
    what = paint_flow(fig, ax, ds, vectors)
    fig.suptitle(roll_title(ds), fontsize=11)
    ax.set_title(what + r" and stream function $\psi$ (red solid > 0, blue dashed < 0)"
                 + "\n" + ds.subtitle(), fontsize=9)
    finish(fig, out("flow"), written, dpi)


# Colour and name of a row's side of the flux threshold on the walls figure
# (FILE.z: 1 above, down; -1 below).
WALL_STATES = ((1, "forestgreen", "down (above the threshold)"),
               (-1, "firebrick", "below the threshold"))


def confidence_text(confidence: float) -> str:
    """A wall's bootstrap confidence as a percentage ('?' without blocks)."""
    return f"{100.0 * confidence:.4g}%" if math.isfinite(confidence) else "?"


def window_line(ax: Axes, value: float, error: float, colour: str, label: str,
                vertical: bool = False) -> None:
    """A window's value (over all blocks) as a line with its error as a band."""
    if not math.isfinite(value):
        return
    line, span = (ax.axvline, ax.axvspan) if vertical else (ax.axhline, ax.axhspan)
    line(value, color=colour, ls="-.", lw=1.2, zorder=3, label=label)
    if math.isfinite(error) and error > 0:
        span(value - error, value + error, color=colour, alpha=0.12, lw=0, zorder=1)




def figure_walls(ds: DataSet, out: Namer, written: list[str], dpi: int) -> None:
    """The two walls' down-flux on the bulk rows against z (FILE.z), each
    row's marker coloured by its state, with the flux threshold."""
    import matplotlib.pyplot as plt
    import numpy as np
    d, meta = ds.z_profile.data, ds.bins.meta
    rows = meta["roll_rows"]
    threshold = rows["flux_threshold"]
    bulk = d["bulk"] > 0.5
    fig, axes = plt.subplots(1, 2, figsize=(11, 6), sharex=True, sharey=True,
                             layout="constrained")
    for ax, side in zip(axes, ("inner", "outer")):
        wall = meta[f"{side}_wall"]
        flux, error, state = d[side], d[f"{side}_err"], d[f"{side}_state"]
        shown = bulk & np.isfinite(flux)
        ax.plot(flux[shown], d["z"][shown], "-", color="0.6", lw=1, zorder=3)
        for value, colour, name in WALL_STATES:
            pick = shown & (state == value)
            if not pick.any():
                continue
            ax.errorbar(flux[pick], d["z"][pick],
                        xerr=np.where(np.isfinite(error), error, 0.0)[pick], fmt="o", ms=6,
                        color=colour, mfc=colour if value else "white", elinewidth=1,
                        capsize=2, zorder=4, label=f"{name}: {int(pick.sum())} rows")
        ax.axvline(0.0, color="0.4", lw=0.8, zorder=2)
        if math.isfinite(threshold):
            ax.axvline(threshold, color="k", ls="--", lw=1.3, zorder=3,
                       label=f"flux threshold {threshold:.3g} "
                             f"({meta['criterion']['flux_fraction']:g} of the larger mean)")
        window_line(ax, wall["mean_down_flux"], wall["error"], "C0",
                    f"mean over the bulk rows: {plus_minus(wall['mean_down_flux'], wall['error'])}",
                    vertical=True)
        bulk_lines(ax, ds)
        ax.set_title(f"{side} wall: {wall['verdict']}, {wall['down']}/{wall['rows']} bulk rows "
                     f"down\n(at least {meta['criterion']['height_fraction']:g} of them in "
                     f"{confidence_text(wall['confidence'])} of the resamples)\nband from the "
                     f"wall to r = {wall['band_edge_r']:.3g}", fontsize=9)
        ax.set_xlabel(ds.label("flux", "down-flux along the wall"))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    axes[0].set_ylabel(ds.label("length", "z"))
    if rows["bulk_rows"] > 0 and math.isfinite(rows["bulk_top"]):
        span = rows["bulk_top"] - rows["bulk_z_lo"]
        axes[0].set_ylim(max(ds.z_lo, rows["bulk_z_lo"] - 0.3 * span - ds.dz),
                         min(ds.z_hi, rows["bulk_top"] + 0.3 * span + ds.dz))
    else:
        axes[0].set_ylim(ds.z_lo, ds.z_hi)
        axes[0].text(0.5, 0.5, "no bulk rows", transform=axes[0].transAxes, ha="center")
    fig.suptitle("the walls' down-flux on the bulk rows (positive: down along the wall)\n"
                 + roll_title(ds).split("\n")[0] + "\n" + ds.subtitle(), fontsize=10)
    finish(fig, out("walls"), written, dpi)


def figure_rolls(ds: DataSet, out: Namer, written: list[str], dpi: int) -> None:
    """The roll series of FILE.rolls: per block psi at the window's extremes,
    the walls' mean down-flux and the order parameter, with the window's
    values and the lag-1 autocorrelations."""
    import matplotlib.pyplot as plt
    import numpy as np
    series, meta = ds.roll_series, ds.bins.meta
    d, auto = series.data, series.meta["autocorrelation"]
    timed = bool(np.all(np.isfinite(d["t_end"])))
    x = d["t_end"] if timed else d["block"]
    ac = lambda key: f"lag-1 autocorrelation {auto[key]:.2f}" if math.isfinite(auto[key]) \
        else "no autocorrelation"
    fig, axes = plt.subplots(3, 1, figsize=(11, 9), sharex=True, layout="constrained")
    extremes = meta["extremes"]
    panels = (
        (axes[0], ds.label("psi"),
         [(f"psi_{side}", colour, marker, rf"$\psi$ at the {side} extreme ({ac('psi_' + side)})",
           extremes[side]["psi"], extremes[side]["error"])
          for side, colour, marker in (("positive", "firebrick", "o"),
                                       ("negative", "navy", "s"))]),
        (axes[1], ds.label("flux", "down-flux"),
         [(f"{side}_flux", colour, marker, f"{side} wall's mean down-flux over the bulk rows",
           meta[f"{side}_wall"]["mean_down_flux"], meta[f"{side}_wall"]["error"])
          for side, colour, marker in (("inner", "C0", "o"), ("outer", "C1", "s"))]),
        (axes[2], "order parameter",
         [("order", "k", "o", f"the block's order parameter ({ac('order')})",
           meta["rolls"]["order"], meta["rolls"]["order_error"])]),
    )
    threshold = meta["roll_rows"]["flux_threshold"]
    if math.isfinite(threshold):
        axes[1].axhline(threshold, color="k", ls="--", lw=1.0,
                        label=f"flux threshold of the window {threshold:.3g}")
    for ax, ylabel, curves in panels:
        for column, colour, marker, label, value, error in curves:
            ax.plot(x, d[column], marker + "-", ms=3.5, lw=0.9, color=colour, label=label)
            window_line(ax, value, error, colour, f"window: {plus_minus(value, error)}")
        ax.axhline(0.0, color="0.4", lw=0.8)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
    axes[2].set_ylim(-0.05, 1.05)
    axes[2].text(1.01, 1.0, "1: counterclockwise", transform=axes[2].transAxes, fontsize=8,
                 va="top")
    axes[2].text(1.01, 0.0, "0: clockwise", transform=axes[2].transAxes, fontsize=8,
                 va="bottom")
    axes[2].set_xlabel("end of the block, t (the run's time units)" if timed else "block")
    fig.suptitle(f"roll series, one point per complete block\n{roll_title(ds)}\n"
                 f"{ds.subtitle()}", fontsize=10)
    finish(fig, out("rolls"), written, dpi)


def figure_modes(ds: DataSet, out: Namer, written: list[str], dpi: int) -> None:
    import matplotlib.pyplot as plt
    d = ds.modes.data
    m, a = d["m"].astype(int), d["amplitude"]
    ntheta = ds.ntheta
    sel = m >= 1
    floor_all, floor_one = d["floor_independent"][sel], d["floor_one_sample"][sel]
    fig, ax = plt.subplots(figsize=(7.5, 5), layout="constrained")
    if not sel.any():
        raise InputError(f"{ds.modes.path}: no mode m >= 1")
    positive = a[sel][a[sel] > 0]
    bottom = float(positive.min()) / 3.0 if positive.size else 0.0
    if positive.size and (floor_all > 0).any():
        bottom = min(bottom, float(floor_all[floor_all > 0].min()) / 3.0)
    ax.vlines(m[sel], bottom, a[sel], color="C0", lw=2)
    ax.plot(m[sel], a[sel], "o", color="C0", label="amplitude $a_m$")
    # The two random-placement floors of each mode (FILE.modes): correlated
    # samples lie between them.
    ax.plot(m[sel], floor_all, "_", color="C3", ms=18, mew=2,
            label="random placement, samples independent")
    ax.plot(m[sel], floor_one, "_", color="C1", ms=18, mew=2,
            label="random placement, one sample's grains")
    if positive.size:
        ax.set_yscale("log")
        ax.set_ylim(bottom=bottom)
    else:
        ax.set_ylim(bottom=0.0)
    ax.set_xlabel("azimuthal mode $m$")
    ax.set_ylabel("relative amplitude $a_m$")
    ax.set_xticks(m[sel] if sel.sum() <= 32 else m[sel][::max(1, sel.sum() // 16)])
    ax.grid(True, which="both", axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"azimuthal modes of the time-averaged density ({ntheta} sectors), "
                 r"$n(\theta) = n_0 (1 + \sum_m a_m \cos(m\theta + \phi_m))$" + "\n"
                 + ds.subtitle(), fontsize=10)
    finish(fig, out("modes"), written, dpi)


# --------------------------------------------------------------------------
# Side-by-side figures of two field files (--compare)
# --------------------------------------------------------------------------

COMPARE_STYLES = (("C0", "o", "-"), ("C3", "s", "--"))


def figure_compare_profiles(sets: Sequence[DataSet], labels: Sequence[str], out: Namer,
                            written: list[str], dpi: int, form: str) -> None:
    """eta(z) on linear and log axes, and the height profiles T_z(z), T_x(z)
    (count-weighted over the reliable bins of each row) of both files."""
    import matplotlib.pyplot as plt
    import numpy as np
    prefix, name = TEMPERATURE_FORMS[form]
    fig, axes = plt.subplots(1, 3, figsize=(14, 5.5), sharey=True, layout="constrained")
    for ds, label, (colour, marker, line) in zip(sets, labels, COMPARE_STYLES):
        z = ds.z_centres
        if ds.z_profile is not None:
            eta, err = ds.z_profile.data["eta"], ds.z_profile.data["eta_err"]
            row_ok = ds.reliable.any(axis=1) & np.isfinite(eta)
            e = np.where(np.isfinite(err), err, 0.0)
            for ax, log in zip(axes[:2], (False, True)):
                ok = row_ok & ((eta > 0) if log else True)
                lower = np.minimum(e, 0.999 * eta) if log else e
                ax.errorbar(eta[ok], z[ok], xerr=[lower[ok], e[ok]], fmt=marker, ls=line,
                            ms=3.5, color=colour, elinewidth=1, capsize=2, label=label,
                            mfc="none" if marker == "s" else colour)
        for comp, fill in (("z", True), ("x", False)):
            value, error = ds.height_profile(f"{prefix}_{comp}")
            ok = np.isfinite(value)
            axes[2].errorbar(value[ok], z[ok], xerr=np.where(np.isfinite(error), error, 0.0)[ok],
                             fmt=marker if fill else "^", ls=line, ms=3.5, color=colour,
                             elinewidth=1, capsize=2, mfc=colour if fill else "none",
                             label=f"$T_{comp}$, {label}")
    axes[0].set_xlim(left=0.0)
    axes[0].set_title(r"$\eta(z)$, linear axis")
    axes[1].set_xscale("log")
    axes[1].set_title(r"$\eta(z)$, log axis")
    axes[2].set_xlim(left=0.0)
    axes[2].set_title(f"$T_z(z)$ and $T_x(z)$, {name} form (mean over each row)")
    for ax in axes[:2]:
        ax.set_xlabel(sets[0].label("eta"))
    axes[2].set_xlabel(sets[0].label("temperature", "T"))
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    axes[0].set_ylabel(sets[0].label("length", "z"))
    axes[0].set_ylim(sets[0].z_lo, sets[0].z_hi)
    fig.suptitle("height profiles: " + " against ".join(
        f"{label} ({ds.subtitle()})" for ds, label in zip(sets, labels)), fontsize=10)
    finish(fig, out("profiles"), written, dpi)


def figure_compare_band(sets: Sequence[DataSet], labels: Sequence[str], out: Namer,
                        written: list[str], dpi: int, form: str) -> None:
    """The radial T_x, T_z profiles over the height band of both files."""
    import matplotlib.pyplot as plt
    import numpy as np
    prefix, name = TEMPERATURE_FORMS[form]
    fig, ax = plt.subplots(figsize=(8, 5.5), layout="constrained")
    bands = []
    for ds, label, (colour, marker, line) in zip(sets, labels, COMPARE_STYLES):
        d = ds.r_profile.data
        band = ds.r_profile.meta["band"]
        bands.append(band)
        in_band = (ds.z_centres >= band[0]) & (ds.z_centres <= band[1])
        column_ok = (ds.reliable & in_band[:, None]).any(axis=0)
        for comp, fill in (("x", True), ("z", False)):
            v, e = d[f"{prefix}_{comp}"], d[f"{prefix}_{comp}_err"]
            ok = column_ok & np.isfinite(v)
            ax.errorbar(d["r"][ok], v[ok], yerr=np.where(np.isfinite(e), e, 0.0)[ok],
                        fmt=marker if fill else "^", ls=line, ms=4, color=colour, capsize=2,
                        elinewidth=1, mfc=colour if fill else "none",
                        label=f"$T_{comp}$, {label}")
    ax.set_xlim(sets[0].r_lo, sets[0].r_hi)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel(sets[0].label("length", "r") + "   (inner wall left)")
    ax.set_ylabel(sets[0].label("temperature", "T"))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=9, ncol=2)
    zl = sets[0].label("length", "z").split(" [")[0].strip("$")
    same = bands[0] == bands[1]
    where = (f"{bands[0][0]:g} $\\leq {zl} \\leq$ {bands[0][1]:g}" if same else
             " and ".join(f"{b[0]:g} to {b[1]:g}" for b in bands))
    ax.set_title(f"radial temperature profiles ({name} form) over the band {where}\n"
                 + "; ".join(f"{label}: {ds.subtitle()}" for ds, label in zip(sets, labels)),
                 fontsize=9)
    finish(fig, out("band"), written, dpi)


def figure_compare_maps(sets: Sequence[DataSet], labels: Sequence[str], out: Namer,
                        written: list[str], dpi: int, form: str, style: str) -> None:
    """eta, T_z and T_x in the (r, z) plane, one row per file, each column
    on one colour range."""
    import matplotlib.pyplot as plt
    import numpy as np
    prefix, name = TEMPERATURE_FORMS[form]
    reduced = sets[0].units["reduced"]
    columns = [("eta", r"$\eta$", sets[0].label("eta"), "viridis")]
    for comp in ("z", "x"):
        symbol = f"T_{comp}" + ("^*" if reduced else "")
        columns.append((f"{prefix}_{comp}", f"${symbol}$ ({name})",
                        sets[0].label("temperature", f"T_{comp}"), "inferno"))
    # Panels of 4.6 inches, of which the colour bar takes about 1.6; the
    # (r, z) axes are drawn to scale.
    ratio = min(3.0, max(0.25, (sets[0].z_hi - sets[0].z_lo) / (sets[0].r_hi - sets[0].r_lo)))
    width, height = 4.6, 3.0 * ratio + 1.0
    fig, axes = plt.subplots(len(sets), len(columns), squeeze=False, layout="constrained",
                             figsize=(width * len(columns), height * len(sets)))
    for j, (column, title, label, cmap) in enumerate(columns):
        values = [ds.masked(column) for ds in sets]
        shown = np.concatenate([v.compressed() for v in values])
        limits = (float(shown.min()), float(shown.max())) if shown.size else None
        for i, (ds, row_label) in enumerate(zip(sets, labels)):
            paint_map(fig, axes[i][j], ds, values[i], label, cmap, style, limits)
            axes[i][j].set_title(f"{title}: {row_label}", fontsize=10)
    fig.suptitle("time-averaged fields, each column on one colour scale\n" + "; ".join(
        f"{label}: {ds.subtitle()}" for ds, label in zip(sets, labels)), fontsize=10)
    finish(fig, out("maps"), written, dpi)


def figure_compare_flow(sets: Sequence[DataSet], labels: Sequence[str], out: Namer,
                        written: list[str], dpi: int, vectors: str) -> None:
    """The flows with psi and the roll classification side by side, on one
    psi colour range and one arrow scale."""
    import matplotlib.pyplot as plt
    import numpy as np
    tops = [float(np.abs(edge_psi(ds).compressed()).max()) if edge_psi(ds).count() else 0.0
            for ds in sets]
    references = [arrow_reference(ds, vectors) for ds in sets]
    positive = [r for r in references if r > 0]
    reference = float(np.mean(positive)) if positive else None
    width, height = map_figsize(sets[0], 6.5, 3.2)
    fig, axes = plt.subplots(1, len(sets), figsize=(width * len(sets), height),
                             layout="constrained")
    what = ""
    for ax, ds, label in zip(axes, sets, labels):
        what = paint_flow(fig, ax, ds, vectors, psi_top=max(tops) or None, reference=reference,
                          legend_columns=1)
        ax.set_title(f"{label}\n{roll_title(ds, narrow=True)}\n{ds.subtitle()}", fontsize=8.5)
    fig.suptitle(what + r" and stream function $\psi$ (red solid > 0, blue dashed < 0), "
                 "one colour range and one arrow scale", fontsize=10)
    finish(fig, out("flow"), written, dpi)


def draw_comparison(sets: Sequence[DataSet], labels: Sequence[str], target: Namer,
                    written: list[str], dpi: int, forms: Sequence[str], style: str, vectors: str,
                    band_only: bool) -> None:
    for ds in sets:
        if ds.r_profile is None and band_only:
            raise InputError(f"{ds.path}.r: no such file (needed for --band-only)")
    sets[0].same_grid(sets[1])
    have_band = all(ds.r_profile is not None for ds in sets)
    for form in forms:
        suffix = "" if len(forms) == 1 else f"-{TEMPERATURE_FORMS[form][0]}"
        named = lambda kind: target(kind + suffix)
        if have_band:
            figure_compare_band(sets, labels, named, written, dpi, form)
        else:
            print(f"{PROG}: note: a .r file is missing, no band comparison", file=sys.stderr)
        if band_only:
            continue
        figure_compare_profiles(sets, labels, named, written, dpi, form)
        figure_compare_maps(sets, labels, named, written, dpi, form, style)
    if not band_only:
        figure_compare_flow(sets, labels, target, written, dpi, vectors)


# --------------------------------------------------------------------------

# The single-file figures, by the end of their names.
FIGURES = ("eta-z", "maps", "band", "flow", "walls", "rolls", "modes")


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Draw PNG figures of the field files written by fix annulus/ave "
                    "(FILE, FILE.z, FILE.r, FILE.rolls, FILE.modes; format 2).")
    parser.add_argument("file", metavar="FILE", help="the per-bin file of fix annulus/ave")
    parser.add_argument("--out", metavar="DIR",
                        help="directory for the PNGs (default: the directory of FILE)")
    parser.add_argument("--prefix", metavar="NAME",
                        help="start of the PNG names (default: the name of FILE)")
    parser.add_argument("--band-only", action="store_true",
                        help="draw only the radial temperature profiles over the band (FILE.r)")
    parser.add_argument("--temperature", choices=("second", "fluctuation", "both"),
                        default="second",
                        help="temperature form of the maps and band profiles: the second "
                             "moment T2 (the study's, default), the fluctuation Tf, or both")
    parser.add_argument("--style", choices=("contour", "cells"), default="contour",
                        help="maps as filled contours of the bin values (default) or as "
                             "the bins themselves")
    parser.add_argument("--vectors", choices=("velocity", "flux"), default="velocity",
                        help="arrows of the flow figure: the mean velocity (v_r, v_z), default, "
                             "or the number flux (j_r, j_z), whose streamlines psi draws")
    parser.add_argument("--compare", metavar="FILE2",
                        help="draw FILE and FILE2 (same grid, e.g. soft and hard spheres) side by "
                             "side instead: eta(z) and T(z), the band profiles, the maps and "
                             "the flows")
    parser.add_argument("--labels", metavar="A,B",
                        help="names of FILE and FILE2 in the side-by-side figures (default: "
                             "their paths)")
    parser.add_argument("--only", metavar="LIST",
                        help="draw only these of the single-file figures, a comma list of "
                             + ", ".join(FIGURES) + " (default: all that the files allow)")
    parser.add_argument("--dpi", type=int, default=150, help="resolution (default 150)")
    return parser


def checked_choices(parser: argparse.ArgumentParser,
                    args: argparse.Namespace) -> tuple[set[str], list[str] | None]:
    """The single-file figures wanted (--only) and the labels of the
    side-by-side figures (None without --compare); a bad option exits
    through parser.error."""
    wanted = set(FIGURES)
    if args.only is not None:
        wanted = {name.strip() for name in args.only.split(",")}
        unknown = sorted(wanted - set(FIGURES))
        if unknown or not wanted:
            parser.error(f"--only: unknown figure(s) {', '.join(unknown) or '(none given)'} "
                         f"(known: {', '.join(FIGURES)})")
        if args.compare is not None or args.band_only:
            parser.error("--only is for the single-file figures (not with --compare or "
                         "--band-only)")
    if args.dpi < 20 or args.dpi > 1200:
        parser.error("--dpi must be from 20 to 1200")
    labels = None
    if args.labels is not None:
        if args.compare is None:
            parser.error("--labels needs --compare")
        labels = [label.strip() for label in args.labels.split(",")]
        if len(labels) != 2 or not all(labels):
            parser.error("--labels takes two non-empty names separated by a comma")
    elif args.compare is not None:
        labels = [args.file, args.compare]
    return wanted, labels


def draw_single(ds: DataSet, args: argparse.Namespace, wanted: set[str], forms: Sequence[str],
                target: Namer, written: list[str]) -> None:
    """The single-file figures wanted, with a note for each that a missing
    companion file rules out."""
    def draw(name: str, function: Callable[..., None], *extra: Any,
             missing: str | None = None) -> None:
        """Figure `name`, if wanted: drawn, or with `missing` (what rules
        it out) a note instead."""
        if name not in wanted:
            return
        if missing is None:
            function(ds, target, written, args.dpi, *extra)
        else:
            print(f"{PROG}: note: {missing}", file=sys.stderr)

    def absent(suffix: str, companion: object, figure: str) -> str | None:
        """The note for a companion file FILE.suffix not read (None: read)."""
        return f"{args.file}.{suffix} not found, no {figure}" if companion is None else None

    draw("eta-z", figure_eta_z, missing=absent("z", ds.z_profile, "eta(z) figure"))
    draw("maps", figure_maps, forms, args.style)
    draw("band", figure_band, forms, missing=absent("r", ds.r_profile, "band profiles"))
    draw("flow", figure_flow, args.vectors)
    draw("walls", figure_walls, missing=absent("z", ds.z_profile, "walls figure"))
    rolls_missing = absent("rolls", ds.roll_series, "roll series figure")
    if ds.roll_series is not None and ds.roll_series.rows == 0:
        rolls_missing = f"{args.file}.rolls has no complete block, no roll series figure"
    draw("rolls", figure_rolls, missing=rolls_missing)
    if ds.modes is not None:
        draw("modes", figure_modes)


def main(argv: Sequence[str] | None = None) -> int:
    parser = make_parser()
    args = parser.parse_args(argv)
    wanted, labels = checked_choices(parser, args)
    try:
        import numpy  # noqa: F401
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
    except ImportError as error:
        print(f"{PROG}: error: needs numpy and matplotlib ({error}); "
              "on Debian: apt-get install python3-numpy python3-matplotlib", file=sys.stderr)
        return 1

    try:
        ds = DataSet(args.file, band_only=args.band_only)
        other = DataSet(args.compare, band_only=args.band_only) if args.compare else None
    except InputError as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 1

    out = args.out if args.out else (os.path.dirname(os.path.abspath(args.file)))
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as error:
        print(f"{PROG}: error: cannot create {out}: {error.strerror}", file=sys.stderr)
        return 1
    prefix = args.prefix if args.prefix else ("compare" if other is not None
                                              else os.path.basename(args.file))
    base = os.path.join(out, prefix + "-")
    forms = ["second", "fluctuation"] if args.temperature == "both" else [args.temperature]
    written: list[str] = []

    def target(kind: str) -> str:
        return base + kind + ".png"

    try:
        if other is not None:
            draw_comparison([ds, other], labels, target, written, args.dpi, forms, args.style,
                            args.vectors, args.band_only)
        elif args.band_only:
            figure_band(ds, target, written, args.dpi, forms)
        else:
            draw_single(ds, args, wanted, forms, target, written)
    except InputError as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 1
    except OSError as error:
        print(f"{PROG}: error: cannot write {error.filename or out}: {error.strerror}",
              file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0
