#!/usr/bin/python3
"""annulus-rolls on real field files: a short run of the monolayer scene
with the engine (2 s of averaging in 20 blocks), then

1. the whole window with the file's own criterion gives the class, the
   order parameter and the walls' verdicts of the file's header (the same
   analysis, from the same data), as a line and as JSON;
2. a part of the window (--blocks) and a whole directory are read;
3. bad input fails with exit status 1 (2 for a bad command line) and a
   message naming the problem: a criterion value out of range (naming the
   keyword and the value), wall bands wider than half the grid, blocks out
   of range or malformed, a format-1 file, a missing FILE.blocks, a
   truncated FILE.blocks, a missing path, a directory without fields.txt;
4. a set mixed from two writings (issue 15, item 4: a writer killed between
   its renames, or two runs writing one FILE) is refused by both readers:
   annulus-rolls for a FILE.blocks, tools/annulus-plot for a FILE.z, each
   naming the file whose header differs.

    test_annulus_rolls.py BUILD_DIR SCENE WORK_DIR
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "support"))
from checks import Checks  # noqa: E402  (the scripts' tally of checks)


def run(command: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(command, capture_output=True, text=True)


def header(path: str) -> dict[str, list[str]]:
    values = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            for key in ("rolls", "inner wall", "outer wall"):
                if line.startswith(f"# {key}: "):
                    values[key] = line[len(key) + 4:].split()
    return values


def check_own_analysis(check: Checks, rolls: str, fields: str) -> None:
    """1. The file's own analysis, as a line and as JSON."""
    head = header(fields)
    line = run([rolls, fields])
    check(line.returncode == 0 and f" {head['rolls'][0]} strength " in line.stdout,
          f"the line gives the header's class ({head['rolls'][0]}): {line.stdout.strip()}")
    out = run([rolls, "--json", fields])
    r = json.loads(out.stdout)[0] if out.returncode == 0 else {}
    check(r.get("class") == head["rolls"][0] and r.get("blocks_in_file") == 20,
          f"JSON: class {r.get('class')}, {r.get('blocks_in_file')} blocks")
    order = float(head["rolls"][head["rolls"].index("order") + 1])
    same_order = (r.get("order") is None and order != order) or \
        (r.get("order") is not None and abs(r["order"] - order) <= 1e-4)
    check(same_order, f"JSON order {r.get('order')} against the header's {order}")
    for side in ("inner", "outer"):
        check(r.get(side, {}).get("verdict") == head[f"{side} wall"][0],
              f"{side} wall verdict {r.get(side, {}).get('verdict')} as the header's")


def check_parts(check: Checks, rolls: str, fields: str, work: str) -> None:
    """2. A part of the window, a directory."""
    part = run([rolls, "--json", "--blocks", "1:10", fields])
    check(part.returncode == 0 and json.loads(part.stdout)[0]["blocks"] == [1, 10],
          "--blocks 1:10 analyses blocks 1 to 10")
    listing = run([rolls, os.path.join(work, "points")])
    check(listing.returncode == 0 and listing.stdout.count("\n") == 1,
          "a directory: its one fields.txt")
    rows = run([rolls, "--rows", "--cells", fields])
    check(rows.returncode == 0 and "inner down-flux" in rows.stdout, "--rows lists the rows")


def check_bad_input(check: Checks, rolls: str, fields: str, work: str) -> None:
    """3. Bad input."""
    old = os.path.join(work, "old.txt")
    with open(fields) as f, open(old, "w") as g:
        g.write(f.read().replace("format 2:", "format 1:", 1))
    truncated = os.path.join(work, "truncated", "fields.txt")
    os.makedirs(os.path.dirname(truncated))
    shutil.copy(fields, truncated)
    with open(fields + ".blocks") as f:
        lines = f.read().splitlines()
    with open(truncated + ".blocks", "w") as g:
        g.write("\n".join(lines[:-1]) + "\n" + lines[-1][: len(lines[-1]) // 2] + "\n")
    lonely = os.path.join(work, "lonely", "fields.txt")
    os.makedirs(os.path.dirname(lonely))
    shutil.copy(fields, lonely)
    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    bad = [
        ([fields, "--height-fraction", "2"], 1, "height_fraction must be in (0, 1], got 2"),
        ([fields, "--flux-fraction", "-0.5"], 1, "flux_fraction must be in [0, 1), got -0.5"),
        ([fields, "--significance", "0"], 1, "significance must be > 0, got 0"),
        ([fields, "--wall-band", "40"], 1, "wider than half the grid's radial range"),
        ([fields, "--blocks", "0:5"], 1, "--blocks 0:5: needs 1 <= FIRST <= LAST"),
        ([fields, "--blocks", "3"], 1, "--blocks 3: expected FIRST:LAST"),
        ([fields, "--blocks", "5:99"], 1, "not within the file's 20 complete blocks"),
        ([old], 1, "format 1 is not supported"),
        ([lonely], 1, "fields.txt.blocks: cannot read"),
        ([truncated], 1, "values, the grid has"),
        ([os.path.join(work, "nothing.txt")], 1, "no such file or directory"),
        ([empty], 1, "no fields.txt below this directory"),
        ([fields, "--order", "1"], 2, "--order"),
        ([fields, "--height-fraction", "half"], 2, "half"),
    ]
    for args, status, message in bad:
        done = run([rolls] + args)
        check(done.returncode == status and message in done.stderr,
              f"{' '.join(os.path.basename(a) for a in args)}: exit {done.returncode}, "
              f"{done.stderr.strip()[:150]}")


def check_mixed_set(check: Checks, rolls: str, fields: str, work: str) -> None:
    """4. A set mixed from two writings: a companion whose samples line is
    that of another writing."""
    mixed = os.path.join(work, "mixed", "fields.txt")
    os.makedirs(os.path.dirname(mixed))
    for suffix in ("", ".z", ".r", ".rolls", ".blocks"):
        if os.path.exists(fields + suffix):
            shutil.copy(fields + suffix, mixed + suffix)

    def other_writing(path: str) -> None:
        with open(path) as f:
            lines = f.read().splitlines(keepends=True)
        at = next(k for k, line in enumerate(lines) if line.startswith("# samples: "))
        words = lines[at].split()
        words[2] = str(int(words[2]) - 1000)
        lines[at] = " ".join(words) + "\n"
        with open(path, "w") as f:
            f.writelines(lines)

    other_writing(mixed + ".blocks")
    done = run([rolls, mixed])
    check(done.returncode == 1 and "fields.txt.blocks" in done.stderr
          and "samples" in done.stderr,
          f"a FILE.blocks of another writing: exit {done.returncode}, {done.stderr.strip()[:200]}")
    shutil.copy(fields + ".blocks", mixed + ".blocks")
    other_writing(mixed + ".z")
    plot = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools",
                        "annulus-plot")
    done = run([sys.executable, plot, "--out", os.path.join(work, "mixed"), mixed])
    check(done.returncode != 0 and "fields.txt.z" in done.stderr
          and "not written together" in done.stderr,
          f"a FILE.z of another writing: exit {done.returncode}, {done.stderr.strip()[-200:]}")


def main(argv: list[str]) -> int:
    build, scene, work = argv
    rolls = os.path.join(build, "annulus-rolls")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    check = Checks()
    point = os.path.join(work, "points", "one")
    made = run([os.path.join(build, "annulus-edmd"), scene, "-q", "-o", point,
                "--set", "run.equilibration={periods: 25}", "--set", "run.averaging={periods: 100}",
                "--set", "binning.block=50", "--set", "output.snapshot=none",
                "--set", "output.data_file=none"])
    if made.returncode != 0:
        print(made.stderr)
        return 1
    fields = os.path.join(point, "fields.txt")
    check_own_analysis(check, rolls, fields)
    check_parts(check, rolls, fields, work)
    check_bad_input(check, rolls, fields, work)
    check_mixed_set(check, rolls, fields, work)
    if check.failures:
        print(f"{len(check.failures)} check(s) failed")
        return 1
    print("annulus-rolls: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
