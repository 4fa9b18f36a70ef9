#!/usr/bin/python3
"""The Python package tools/annulus (docs/python.rst) on a real field-file
set: a short run of the monolayer scene with the engine (25 drive periods of
averaging in 5 blocks, 4 azimuthal sectors: FILE, FILE.z, FILE.r,
FILE.rolls, FILE.modes), then

1. `import annulus` with tools/ on sys.path gives the reader and the tools'
   entry points;
2. annulus.read_fields(FILE) gives the grid of the '# grid' line, every
   bin's values as the file's text has them (read here without the
   package), the header's samples, rolls and cells, and companions with
   one row per height (FILE.z), per radius (FILE.r), per block
   (FILE.rolls) and per mode (FILE.modes);
3. height_profile() is the count-weighted mean over each row's reliable
   bins;
4. a set mixed from two writings is refused, naming the companion and the
   header line that differs: FILE.z with another '# samples:' line, FILE.r
   with another '# window' line; an untouched copy of the set is read;
   a format-1 file is refused.

    test_annulus_package.py BUILD_DIR SCENE WORK_DIR
"""
from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
from collections.abc import Callable

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(REPO, "tools"), os.path.join(REPO, "tests", "support")]
from checks import Checks  # noqa: E402  (the scripts' tally of checks)
import annulus  # noqa: E402
import numpy as np  # noqa: E402

COMPANIONS = ("", ".z", ".r", ".rolls", ".modes", ".blocks")



def file_table(path: str) -> tuple[list[str], list[list[str]], dict[str, list[str]]]:
    """The columns, the data rows (as text) and the header lines' words by
    their first word, read without the package."""
    columns: list[str] = []
    rows: list[list[str]] = []
    header: dict[str, list[str]] = {}
    with open(path) as f:
        for line in f:
            if line.startswith("# columns:"):
                columns = line.split(":", 1)[1].split()
            elif line.startswith("# "):
                words = line[2:].split()
                header.setdefault(words[0].rstrip(":"), words)
            elif line.strip():
                rows.append(line.split())
    return columns, rows, header


def same_values(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal arrays, NaN where the other has NaN."""
    return a.shape == b.shape and bool(np.all((a == b) | (np.isnan(a) & np.isnan(b))))


def check_bins(check: Checks, fields: str, ds: annulus.DataSet) -> None:
    columns, rows, header = file_table(fields)
    grid = header["grid"]
    nr, nz, ntheta = (int(grid[grid.index(key) + 1]) for key in ("nr", "nz", "ntheta"))
    check((ds.nr, ds.nz, ds.ntheta) == (nr, nz, ntheta),
          f"grid {ds.nr} x {ds.nz} x {ds.ntheta}, the file's {nr} x {nz} x {ntheta}")
    check(ds.bins.rows == len(rows) == nr * nz, f"{ds.bins.rows} bins, {len(rows)} rows")
    check(ds.bins.columns == columns, "the columns of the '# columns:' line, in order")
    ir, iz = columns.index("ir"), columns.index("iz")
    for name in ("eta", "T2_z", "v_r", "psi", "reliable"):
        text = np.full((nz, nr), np.nan)
        k = columns.index(name)
        for row in rows:
            text[int(row[iz]), int(row[ir])] = float(row[k])
        check(same_values(ds.grid_of(name), text), f"column {name} by (iz, ir) as in the file")
    reliable = ds.grid_of("reliable") == 1.0
    check(bool(np.array_equal(ds.reliable, reliable)) and 0 < reliable.sum() < nr * nz,
          f"{int(reliable.sum())} of {nr * nz} bins reliable, as the file's column")
    masked = ds.masked("eta")
    check(bool(np.array_equal(np.ma.getmaskarray(masked), ~reliable | np.isnan(ds.grid_of("eta")))),
          "masked(): the unreliable and non-finite bins masked")
    samples = header["samples"]
    meta = ds.bins.meta
    check(meta["samples"]["samples"] == int(samples[1]) and
          meta["samples"]["blocks"] == int(samples[3]) == 5,
          f"{meta['samples']['samples']} samples in {meta['samples']['blocks']} blocks, "
          f"the file's {samples[1]} in {samples[3]} (5 asked)")
    check(meta["rolls"]["name"] == header["rolls"][1] and
          meta["rolls"]["code"] == int(header["rolls"][3]),
          f"rolls: {meta['rolls']['name']} code {meta['rolls']['code']}, the file's "
          f"{header['rolls'][1]} code {header['rolls'][3]}")
    check(len(meta["cells"]) == int(header["cells"][1]) and
          [c["number"] for c in meta["cells"]] == list(range(1, len(meta["cells"]) + 1)),
          f"{len(meta['cells'])} '# cell K:' lines, the '# cells:' line's {header['cells'][1]}")
    # The engine's collisions of each kind, as its '# contacts KIND:' lines
    # give them (the monolayer has a base, both walls and no lid; the first
    # line is the grains').
    contacts, first = meta["contacts"], header["contacts"]
    check(sorted(contacts) == ["base", "grains", "inner", "outer"] and first[1] == "grains:" and
          contacts["grains"]["collisions"] == int(first[first.index("collisions") + 1]) and
          all(c["collisions"] > 0 and c["e_energy"] >= c["e_set"] - 1e-9
              for c in contacts.values()),
          f"contacts lines for {sorted(contacts)}, the grains' collisions as in the file, "
          "each e_energy >= e_set")
    check(meta["units"]["reduced"] and math.isclose(meta["units"]["sigma"], 0.005)
          and math.isclose(ds.r_lo, 17.5 / 5.0) and math.isclose(ds.r_hi, 72.5 / 5.0),
          f"reduced units, sigma {meta['units']['sigma']}, r {ds.r_lo:g} to {ds.r_hi:g} sigma")


def check_companions(check: Checks, ds: annulus.DataSet) -> None:
    z, r, series, modes = ds.z_profile, ds.r_profile, ds.roll_series, ds.modes
    check(z is not None and z.rows == ds.nz and same_values(z.data["z"], ds.z_centres),
          "FILE.z: one row per height, at the bins' centres")
    check(r is not None and r.rows == ds.nr and len(r.meta["band"]) == 2,
          "FILE.r: one row per radius, with its '# band:' line")
    check(series is not None and series.rows == ds.bins.meta["samples"]["blocks"],
          f"FILE.rolls: one row per block ({series.rows if series else None})")
    check(modes is not None and modes.rows >= 2 and list(modes.data["m"][:2]) == [0.0, 1.0],
          f"FILE.modes: modes m = 0, 1, ... ({modes.rows if modes else None} rows)")


def check_height_profile(check: Checks, ds: annulus.DataSet) -> None:
    value, error = ds.height_profile("T2_z")
    w, v, e = ds.grid_of("count"), ds.grid_of("T2_z"), ds.grid_of("T2_z_err")
    worst = 0.0
    rows = 0
    for iz in range(ds.nz):
        use = ds.reliable[iz] & np.isfinite(v[iz]) & np.isfinite(e[iz]) & (w[iz] > 0)
        if not use.any():
            worst = max(worst, 0.0 if math.isnan(value[iz]) else math.inf)
            continue
        rows += 1
        mean = float(np.sum(w[iz][use] * v[iz][use]) / np.sum(w[iz][use]))
        spread = float(math.sqrt(np.sum((w[iz][use] * e[iz][use]) ** 2)) / np.sum(w[iz][use]))
        worst = max(worst, abs(value[iz] - mean) / mean, abs(error[iz] - spread) / spread)
    check(rows > 0 and worst < 1e-12, f"height_profile(T2_z) over {rows} rows: the count-weighted "
          f"mean and its error (largest relative difference {worst:.2g})")


def refused(read: Callable[[], object]) -> str:
    """The message of the InputError that read raises ('' when it reads)."""
    try:
        read()
    except annulus.InputError as error:
        return str(error)
    return ""


def rewrite_line(path: str, start: str, word: int, change: Callable[[str], str]) -> None:
    """Changes one word of the header line that starts with start."""
    with open(path) as f:
        lines = f.read().splitlines(keepends=True)
    at = next(k for k, line in enumerate(lines) if line.startswith(start))
    words = lines[at].split()
    words[word] = change(words[word])
    lines[at] = " ".join(words) + "\n"
    with open(path, "w") as f:
        f.writelines(lines)


def copy_set(fields: str, directory: str) -> str:
    os.makedirs(directory)
    copy = os.path.join(directory, "fields.txt")
    for suffix in COMPANIONS:
        if os.path.exists(fields + suffix):
            shutil.copy(fields + suffix, copy + suffix)
    return copy


def check_mixed_sets(check: Checks, fields: str, work: str) -> None:
    whole = copy_set(fields, os.path.join(work, "whole"))
    check(refused(lambda: annulus.read_fields(whole)) == "", "an untouched copy of the set is read")
    samples = copy_set(fields, os.path.join(work, "mixed-samples"))
    rewrite_line(samples + ".z", "# samples: ", 2, lambda n: str(int(n) - 1000))
    message = refused(lambda: annulus.read_fields(samples))
    check(message.startswith(samples + ".z: its '# samples:' line differs from that of "
                             + samples) and "not written together" in message,
          f"a FILE.z of another writing: {message!r}")
    window = copy_set(fields, os.path.join(work, "mixed-window"))
    rewrite_line(window + ".r", "# window ", 5, lambda t: repr(float(t) + 0.5))
    message = refused(lambda: annulus.read_fields(window))
    check(message.startswith(window + ".r: its '# window") and "not written together" in message,
          f"a FILE.r of another writing: {message!r}")
    old = os.path.join(work, "format1.txt")
    with open(fields) as f, open(old, "w") as g:
        g.write(f.read().replace("format 2:", "format 1:", 1))
    message = refused(lambda: annulus.FieldFile(old, annulus.BIN_COLUMNS))
    check("format 1 is no longer read" in message, f"a format-1 file: {message!r}")


def check_comparison(check: Checks) -> None:
    """The cross-check's chi^2 of a profile: rows empty in both runs (no
    grain above the bed: value and error 0) agree exactly and count 0; a
    difference where both errors are 0 stays infinitely significant."""
    zero = [0.0, 0.0]
    r = annulus.crosscheck.compare("p", [1.0, 2.0] + zero, [0.1, 0.1] + zero,
                                   [1.2, 2.0] + zero, [0.1, 0.1] + zero, np)
    check(r["n"] == 4 and abs(r["chi2"] - 0.5) < 1e-12 and r["within"] == 4,
          f"compare: rows empty in both runs count as agreeing (chi2 {r['chi2']}, expected "
          "(2^2/2 + 0) / 4 = 0.5)")
    r = annulus.crosscheck.compare("p", [1.0, 1.0], [0.0, 0.1], [2.0, 1.0], [0.0, 0.1], np)
    check(r["chi2"] == float("inf"), f"compare: a difference without error: chi2 {r['chi2']}")


def main(argv: list[str]) -> int:
    build, scene, work = argv
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    check = Checks()
    check(all(callable(f) for f in (annulus.read_fields, annulus.plot.main,
                                    annulus.crosscheck.main, annulus.phase_map.main)),
          "import annulus: read_fields and the tools' main functions")
    run = os.path.join(work, "run")
    made = subprocess.run([os.path.join(build, "annulus-edmd"), scene, "-q", "-o", run,
                           "--set", "run.equilibration={periods: 25}",
                           "--set", "run.averaging={periods: 25}", "--set", "binning.block=50",
                           "--set", "binning.sectors=4", "--set", "output.snapshot=none",
                           "--set", "output.data_file=none"], capture_output=True, text=True)
    if made.returncode != 0:
        print(made.stderr)
        return 1
    fields = os.path.join(run, "fields.txt")
    ds = annulus.read_fields(fields)
    check_bins(check, fields, ds)
    check_companions(check, ds)
    check_height_profile(check, ds)
    check_mixed_sets(check, fields, work)
    check_comparison(check)
    if check.failures:
        print(f"{len(check.failures)} check(s) failed")
        return 1
    print("annulus package: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
