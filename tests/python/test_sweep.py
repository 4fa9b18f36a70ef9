#!/usr/bin/python3
"""tools/annulus-sweep (docs/annulus_sweep.rst) without a cluster:

1. the sweep file: lists, ranges (count, step, log scale, units, whole
   numbers), explicit points, a swept seed, YAML 1.2 numbers (1e-4) and
   Slurm times (1:00:00) as annulus-edmd and sbatch read them, JSON as YAML,
   the points' directory names, the values as YAML for --set;
2. bad sweep files fail with a message naming the key: the tool's own
   checks, and annulus-edmd --check on every point (an unknown key, a value
   of the wrong type or out of range) before any directory is made;
3. the resume rule on a short local sweep of three one-layer points: a
   deleted and a torn result.json are redone, the third point is not
   touched, and the table is the same again (the engine is deterministic
   for a seed); a sweep of other settings into the directory, and a resume
   after the scene changed, are refused;
4. the Slurm backend against stand-in sbatch, sinfo, squeue and sacct
   commands: no sbatch on PATH and a controller that does not answer are
   clear errors; the job array's options (the array with its throttle, the
   per-task cores and MPI ranks, the partition, an --sbatch option), the
   table job after it; status from the queue and from sacct; a local resume
   refuses the queued points; resume submits only the point that is neither
   done nor queued, with the same throttle; a task runs its point from the
   directory alone; MPI soft-sphere points ask for their ranks as tasks.

The real Slurm cluster is tests/slurm/test_slurm_sweep.py.

    test_sweep.py BUILD_DIR SCENE WORK_DIR     (SCENE: phase_map_one_layer.yaml)
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from typing import Any

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
from annulus import sweep_file, sweep_run  # noqa: E402

TOOL = os.path.join(REPO, "tools", "annulus-sweep")
SHORT = {"run.equilibration": {"periods": 20}, "run.averaging": {"periods": 30},
         "binning.block": 10}
failures: list[str] = []


def check(ok: bool, what: str) -> bool:
    """Record a check; what's first line is printed when it holds, all of it
    when it fails."""
    print(("ok   " + what.splitlines()[0]) if ok else ("FAIL " + what), flush=True)
    if not ok:
        failures.append(what)
    return ok


def write(path: str, data: Any) -> str:
    """A sweep file: JSON (which is YAML) from data, or the text given."""
    with open(path, "w") as f:
        f.write(data if isinstance(data, str) else json.dumps(data, indent=1))
    return path


def tool(args: list[str], env: dict[str, str], timeout: float = 120) -> \
        subprocess.CompletedProcess[str]:
    return subprocess.run([TOOL] + args, env=env, capture_output=True, text=True,
                          timeout=timeout)


def check_parsing(work: str, scene: str) -> None:
    """1. What the sweep file's values become."""
    path = write(os.path.join(work, "parse.yaml"), f"""
scene: {scene}
engine: lammps
lammps: {{contact_time: 3e-4, steps_per_contact: 20, ranks: 2}}
set: {{tc: 1e-6, binning.reduced: yes}}
grid:
  restitution.outer: {{from: 0.2, to: 1.0, count: 5}}
  grains.count: {{from: 500, to: 1500, step: 500}}
slurm: {{time: 1:00:00, cpus_per_task: 2}}
""")
    spec = sweep_file.read_spec(path)
    outer = sorted({p["restitution.outer"] for p in spec.points})
    counts = sorted({p["grains.count"] for p in spec.points})
    check(outer == [0.2, 0.4, 0.6, 0.8, 1.0] and counts == [500, 1000, 1500]
          and all(isinstance(c, int) for c in counts) and len(spec.points) == 15,
          f"grid: count and step ranges, whole numbers kept whole ({outer}, {counts})")
    check(spec.points[0] == {"restitution.outer": 0.2, "grains.count": 500} and
          spec.points[1]["grains.count"] == 1000, "grid order: the last key varies fastest")
    check(spec.lammps["contact_time"] == 3e-4 and spec.set["tc"] == 1e-6 and
          spec.slurm["time"] == "1:00:00" and spec.set["binning.reduced"] is True,
          f"YAML 1.2 numbers 1e-4 as numbers, a time 1:00:00 as a word (got "
          f"{spec.lammps['contact_time']!r}, {spec.set['tc']!r}, {spec.slurm['time']!r})")
    log = sweep_file.range_values({"from": 1, "to": 100, "count": 3, "scale": "log"}, "x")
    unit = sweep_file.range_values({"from": 3, "to": 4, "count": 3, "unit": "sigma"}, "x")
    check(log == [1, 10, 100] and unit == [{"sigma": 3.0}, {"sigma": 3.5}, {"sigma": 4.0}],
          f"log scale and units: {log}, {unit}")
    mixed = write(os.path.join(work, "mixed.json"), {
        "scene": scene, "grid": {"seed": [1, 2]},
        "points": [{"seed": 7}], "set": dict(SHORT)})
    spec = sweep_file.read_spec(mixed)
    check(spec.seed is None and [p["seed"] for p in spec.points] == [1, 2, 7],
          "a JSON sweep file; a swept seed with an explicit point after the grid")
    names = sweep_file.point_names(["restitution.inner", "restitution.outer"],
                                   [{"restitution.inner": 0.2, "restitution.outer": 0.6}])
    radii = sweep_file.point_names(["domain.inner_radius", "restitution.inner"],
                                   [{"domain.inner_radius": {"sigma": 3.5},
                                     "restitution.inner": 1}])
    same = sweep_file.point_names(["a.inner", "b.inner"], [{"a.inner": "x", "b.inner": 2}])
    long = sweep_file.point_names(["description"], [{"description": "x" * 100}])
    check(names == ["inner0.2_outer0.6"] and radii == ["inner_radius3.5sigma_inner1"] and
          same == ["a-innerx_b-inner2"] and len(long[0]) == 71 and long[0][60] == "-",
          f"point names {names}, {radii}, {same}, {long}")
    try:
        sweep_file.point_names(["a"], [{"a": "x y"}, {"a": "x_y"}])
        check(False, "two points with one name are refused")
    except sweep_run.UsageError as error:
        check("the same directory name ax-y" in str(error), f"two points, one name: {error}")
    from annulus.slurm import indices
    check(indices("[0-3%2]") == ["0", "1", "2", "3"] and indices("1,4-8:2") == ["1", "4", "6",
                                                                             "8"]
          and indices("7") == ["7"] and indices("N/A") == [],
          "the array indices of a Slurm record of tasks that never started")
    texts = [sweep_run.yaml_text(v) for v in ({"sigma": 3.5}, "yes", True, 0.1, [1, "sine"],
                                              "a b")]
    check(texts == ["{sigma: 3.5}", '"yes"', "true", "0.1", "[1, sine]", '"a b"'],
          f"values as YAML for --set: {texts}")


BAD_FILES = [
    ({"grid": {"restitution.inner": [0.2]}, "colour": 1}, "unknown key colour"),
    ({"grid": {"restitution.inner": {"from": 0.2, "to": 0.1, "count": 2}}}, "to >= from"),
    ({"grid": {"restitution.inner": {"from": 0.2, "to": 0.4, "num": 2}}}, "unknown key num"),
    ({"grid": {"restitution.inner": {"from": 0.2, "to": 0.4, "count": 2.5}}},
     "count must be a whole number"),
    ({"grid": {"restitution.inner": [0.2, 0.2]}}, "0.2 is given twice"),
    ({"grid": {"restitution.inner": []}}, "non-empty list"),
    ({"grid": {"output.fields": ["a", "b"]}}, "the sweep sets this key itself"),
    ({"grid": {"restitution inner": [0.2]}}, "is not a scene key"),
    ({"grid": {"restitution.inner": [0.2]}, "set": {"restitution.inner": 0.3}},
     "both swept and in set"),
    ({"grid": {"restitution.inner": [0.2]}, "set": {"seed": 3}}, "set: seed"),
    ({"grid": {"seed": [1, 2]}, "seed": 3}, "seed is swept"),
    ({"grid": {"restitution.inner": [0.2]}, "points": [{"restitution.outer": 0.3}]},
     "every point gives the swept keys"),
    ({"points": [{"restitution.inner": 0.2}, {"restitution.inner": 0.2}]}, "given twice"),
    ({"set": {"tc": 1e-6}}, "no point"),
    ({"grid": {"restitution.inner": [0.2]}, "engine": "gromacs"}, "engine must be edmd or"),
    ({"grid": {"restitution.inner": [0.2]}, "lammps": {"law": "hooke"}},
     "only with engine lammps"),
    ({"grid": {"restitution.inner": [0.2]}, "engine": "lammps", "lammps": {"law": "x"}},
     "lammps.law must be hooke or hertz"),
    ({"grid": {"restitution.inner": [0.2]}, "engine": "lammps",
      "lammps": {"contact_time": -1}}, "lammps.contact_time must be a number > 0"),
    ({"grid": {"restitution.inner": [0.2]}, "slurm": {"cpus_per_task": 0}},
     "slurm.cpus_per_task must be a whole number >= 1"),
    ({"grid": {"restitution.inner": [0.2]}, "slurm": {"partiton": "a"}},
     "slurm: unknown key partiton"),
    ({"grid": {"restitution.inner": [0.2]}, "slurm": {"options": ["time=1"]}},
     "slurm.options must be a list of sbatch options"),
    ({"grid": {"restitution.inner": [0.2]}, "scene": "no-such.yaml"}, "no scene file"),
]
# Points that only annulus-edmd --check refuses: (the grid, the message).
ENGINE_REFUSES = [
    ({"restitution.innr": [0.2, 0.4]}, "unknown key restitution.innr"),
    ({"restitution.inner": [0.2, "abc"]}, "restitution.inner must be a number"),
    ({"restitution.inner": [0.2, -0.4]}, "restitution.inner must be >= 0"),
    ({"drive.amplitude": [{"sigma": 0.3}, {"sgma": 0.3}]}, "unknown unit"),
]


def check_bad_files(work: str, scene: str, env: dict[str, str]) -> None:
    """2. Bad sweep files: exit 2, the key named, no directory made."""
    for i, (data, message) in enumerate(BAD_FILES):
        path = write(os.path.join(work, f"bad{i}.json"), dict({"scene": scene}, **data))
        done = tool(["run", path, "--out", os.path.join(work, "never")], env)
        check(done.returncode == 2 and message in done.stderr,
              f"bad sweep file {data}: exit {done.returncode}, {done.stderr.strip()!r}")
    dup = write(os.path.join(work, "dup.yaml"), f"scene: {scene}\ngrid:\n  seed: [1]\n"
                "  seed: [2]\n")
    done = tool(["run", dup], env)
    check(done.returncode == 2 and "line 4: key 'seed' given twice" in done.stderr,
          f"a key given twice: {done.stderr.strip()!r}")
    for grid, message in ENGINE_REFUSES:
        path = write(os.path.join(work, "engine.json"), {"scene": scene, "grid": grid})
        done = tool(["run", path, "--out", os.path.join(work, "never")], env)
        check(done.returncode == 2 and message in done.stderr and
              "annulus-edmd --check" in done.stderr, f"annulus-edmd refuses {grid}: exit "
              f"{done.returncode}, {done.stderr.strip()!r}")
    check(not os.path.exists(os.path.join(work, "never")), "no directory made for a bad file")
    done = tool(["run", path, "-j", "0"], env)
    check(done.returncode == 2 and "-j/--jobs must be >= 1" in done.stderr, "-j 0 refused")
    done = tool(["run", path, "--throttle", "2"], env)
    check(done.returncode == 2 and "--throttle: not with --backend local" in done.stderr,
          "--throttle without slurm refused")


def table_rows(path: str) -> list[list[str]]:
    """The rows of results.txt without the run times (the last two columns)."""
    with open(path) as f:
        return [line.split()[:-2] for line in f if line.strip() and not line.startswith("#")]


def check_resume(work: str, scene: str, env: dict[str, str]) -> None:
    """3. The resume rule, and directories of other settings."""
    own_scene = os.path.join(work, "scene.yaml")
    shutil.copy(scene, own_scene)
    data = {"scene": own_scene, "set": SHORT, "grid": {"restitution.outer": [0.4, 0.7, 1.0]}}
    path = write(os.path.join(work, "local.json"), data)
    out = os.path.join(work, "local")
    first = tool(["run", path, "--out", out, "-j", "2"], env)
    if not check(first.returncode == 0, f"a local sweep: exit {first.returncode} "
                 f"{first.stderr.strip()}"):
        return
    before = table_rows(os.path.join(out, "results.txt"))
    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    check(len(before) == 3 and [r[0] for r in before] == ["0.4", "0.7", "1"] and
          len(results["points"]) == 3 and results["missing"] == [],
          f"three rows in results.txt and strict results.json ({[r[:3] for r in before]})")
    names = ["outer0.4", "outer0.7", "outer1"]
    results_of = [os.path.join(out, "points", n, "result.json") for n in names]
    stamp = os.stat(results_of[0]).st_mtime_ns
    os.remove(results_of[1])
    with open(results_of[2], "r+") as f:
        f.truncate(100)
    again = tool(["resume", out, "-j", "2"], env)
    check(again.returncode == 0 and "1 done before, 2 to run" in again.stdout and
          again.stdout.count("(done before, skipped)") == 1,
          f"resume redoes the deleted and the torn result\n{again.stdout}{again.stderr}")
    check(os.stat(results_of[0]).st_mtime_ns == stamp, "resume left the done point alone")
    check(table_rows(os.path.join(out, "results.txt")) == before,
          "the redone points give the same rows (same seed)")
    status = tool(["status", out, "--json"], env)
    counts = json.loads(status.stdout)["counts"] if status.returncode == 0 else {}
    check(counts.get("done") == 3, f"status: {counts}")
    other = write(os.path.join(work, "other.json"), dict(data, seed=2))
    done = tool(["run", other, "--out", out], env)
    check(done.returncode == 1 and "other settings (seed differ)" in done.stderr,
          f"a sweep of other settings into the directory: {done.stderr.strip()!r}")
    with open(own_scene, "a") as f:
        f.write("# changed\n")
    done = tool(["resume", out], env)
    check(done.returncode == 1 and "changed since the sweep was set up" in done.stderr,
          f"a resume after the scene changed: {done.stderr.strip()!r}")


FAKE = {
    # sinfo answers, sbatch records its arguments and prints job ids 123, 124, ...
    "sinfo": "echo 'test up'",
    "sbatch": 'echo "$@" >> "$FAKE_LOG"; n=$(wc -l < "$FAKE_LOG"); echo $((122 + n))',
    "squeue": 'cat "$FAKE_QUEUE" 2>/dev/null; true',
    "sacct": "echo '123_2|FAILED|1:0'",
    "scancel": 'echo "scancel $@" >> "$FAKE_LOG"',
}


def fake_slurm(work: str, broken: bool = False) -> str:
    """A directory of stand-in Slurm commands (sinfo exits 1 when broken)."""
    bin_dir = os.path.join(work, "fake-bin-broken" if broken else "fake-bin")
    os.makedirs(bin_dir, exist_ok=True)
    for name, body in FAKE.items():
        if broken and name == "sinfo":
            body = "echo 'sinfo: error: Unable to contact slurm controller' >&2; exit 1"
        with open(os.path.join(bin_dir, name), "w") as f:
            f.write("#!/bin/sh\n" + body + "\n")
        os.chmod(os.path.join(bin_dir, name), 0o755)
    return bin_dir


def check_slurm_errors(work: str, path: str, env: dict[str, str]) -> None:
    """4a. No Slurm, and Slurm not reachable."""
    empty = os.path.join(work, "empty-bin")
    os.makedirs(empty, exist_ok=True)
    done = tool(["run", path, "--out", os.path.join(work, "s0"), "--backend", "slurm"],
                dict(env, PATH=empty))
    check(done.returncode == 1 and "no sbatch on PATH" in done.stderr,
          f"no Slurm here: {done.stderr.strip()!r}")
    broken = fake_slurm(work, broken=True)
    done = tool(["run", path, "--out", os.path.join(work, "s0"), "--backend", "slurm"],
                dict(env, PATH=broken + os.pathsep + env["PATH"]))
    check(done.returncode == 1 and "Slurm is not reachable: sinfo exited with 1" in done.stderr
          and "Unable to contact" in done.stderr, f"Slurm not reachable: {done.stderr!r}")
    check(not os.path.exists(os.path.join(work, "s0")), "no directory made without Slurm")


def sbatch_calls(log: str) -> list[list[str]]:
    with open(log) as f:
        return [line.split() for line in f if not line.startswith("scancel")]


def check_slurm_backend(work: str, scene: str, env: dict[str, str]) -> None:
    """4b. The job arrays, status and resume, against stand-in commands."""
    log, queue = os.path.join(work, "sbatch.log"), os.path.join(work, "queue.txt")
    env = dict(env, PATH=fake_slurm(work) + os.pathsep + env["PATH"], FAKE_LOG=log,
               FAKE_QUEUE=queue)
    data = {"scene": scene, "set": SHORT, "grid": {"restitution.outer": [0.4, 0.7, 1.0]},
            "slurm": {"partition": "short", "cpus_per_task": 2}}
    path = write(os.path.join(work, "slurm.json"), data)
    check_slurm_errors(work, path, env)
    out = os.path.join(work, "on-slurm")
    done = tool(["run", path, "--out", out, "--backend", "slurm", "--throttle", "2",
                 "--sbatch=--time=1:00:00"], env)
    calls = sbatch_calls(log) if os.path.exists(log) else []
    if not check(done.returncode == 0 and len(calls) == 2, f"run --backend slurm: exit "
                 f"{done.returncode}, {done.stderr.strip()}, sbatch called {len(calls)} times"):
        return
    array, table = calls
    task = os.path.join(out, "slurm", "task.sh")
    listing = os.path.join(out, "slurm", "points-1.txt")
    check(all(w in array for w in ("--array=0-2%2", "--partition=short", "--ntasks=1",
                                   "--cpus-per-task=2", "--time=1:00:00", f"--chdir={out}"))
          and array[-2:] == [task, listing], f"the job array's options: {array}")
    check("--dependency=afterany:123" in table and table[-1].endswith("table.sh"),
          f"the table job after the array: {table}")
    with open(listing) as f:
        check(f.read().split() == ["outer0.4", "outer0.7", "outer1"], "the array's point list")
    with open(task) as f:
        check(" task " in f.read(), "task.sh runs 'annulus-sweep task'")
    with open(queue, "w") as f:
        f.write("123|0|RUNNING\n123|1|PENDING\n124|N/A|PENDING\n")
    status = tool(["status", out, "--json"], env)
    states = json.loads(status.stdout)["points"] if status.returncode == 0 else {}
    got = {n: s["state"] for n, s in states.items()}
    check(got == {"outer0.4": "running", "outer0.7": "pending", "outer1": "failed"} and
          "123_2 FAILED exit 1:0" in states["outer1"]["detail"],
          f"status from squeue and sacct: {states}")
    done = tool(["resume", out, "--backend", "local"], env)
    check(done.returncode == 1 and "2 point(s) of" in done.stderr and
          "are running or queued (outer0.4 outer0.7)" in done.stderr,
          f"a local resume leaves the queued points alone: {done.stderr.strip()!r}")
    done = tool(["resume", out], env)
    calls = sbatch_calls(log)
    check(done.returncode == 0 and len(calls) == 4 and "--array=0-0%2" in calls[2] and
          "--time=1:00:00" in calls[2], f"resume submits one point, same options: "
          f"{calls[2:]} {done.stderr.strip()}")
    with open(os.path.join(out, "slurm", "points-2.txt")) as f:
        check(f.read().split() == ["outer1"], "resume submits only the point not queued")
    task_env = dict(env, SLURM_ARRAY_JOB_ID="123", SLURM_ARRAY_TASK_ID="0")
    ran = subprocess.run([task, listing], env=task_env, capture_output=True, text=True,
                         timeout=120)
    check(ran.returncode == 0 and os.path.exists(os.path.join(out, "points", "outer0.4",
                                                              "result.json")),
          f"task.sh runs its point\nexit {ran.returncode} {ran.stdout} {ran.stderr}")
    with open(queue, "w") as f:
        f.write("")
    status = tool(["status", out, "--json"], env)
    states = json.loads(status.stdout)["points"] if status.returncode == 0 else {}
    check(states.get("outer0.4", {}).get("state") == "done", f"status after the task: {states}")


def check_mpi_tasks(work: str, scene: str, env: dict[str, str]) -> None:
    """4c. Soft-sphere points on MPI ranks: --ntasks and the launcher."""
    log = os.path.join(work, "sbatch-mpi.log")
    env = dict(env, PATH=fake_slurm(work) + os.pathsep + env["PATH"], FAKE_LOG=log,
               FAKE_QUEUE=os.path.join(work, "none"))
    path = write(os.path.join(work, "mpi.json"), {
        "scene": scene, "engine": "lammps", "lammps": {"ranks": 4}, "set": SHORT,
        "grid": {"restitution.outer": [0.4]}, "slurm": {"table_job": False}})
    out = os.path.join(work, "mpi")
    done = tool(["run", path, "--out", out, "--backend", "slurm"], env)
    calls = sbatch_calls(log) if os.path.exists(log) else []
    check(done.returncode == 0 and len(calls) == 1 and "--ntasks=4" in calls[0] and
          "--array=0-0" in calls[0], f"MPI points: one array of 4-rank tasks, no table "
          f"job: {calls} {done.stderr.strip()}")
    with open(os.path.join(out, "plan.json")) as f:
        plan = json.load(f)
    from annulus.sweep import Settings
    point = sweep_run.Point({"restitution.outer": 0.4}, "p", "/p")
    sweep_run.plan_steps(Settings(plan), point, "edmd", "lmp")
    check(point.steps[2][0][:4] == ["mpirun", "-np", "4", "lmp"],
          f"the soft-sphere step under mpirun: {point.steps[2][0][:5]}")


def main() -> int:
    build, scene, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ, ANNULUS_BUILD_DIR=os.path.abspath(build))
    scene = os.path.abspath(scene)
    check_parsing(work, scene)
    check_bad_files(work, scene, env)
    check_resume(work, scene, env)
    check_slurm_backend(work, scene, env)
    check_mpi_tasks(work, scene, env)
    print("sweep tests: " + ("all checks passed" if not failures else
                             f"{len(failures)} check(s) failed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
