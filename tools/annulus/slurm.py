"""The Slurm backend of tools/annulus-sweep (docs/annulus_sweep.rst): the
points of a sweep submitted as job arrays (sbatch --array, one point per
array task, a throttle on the tasks running at once), the states of the
tasks (squeue; sacct or scontrol for the ended ones), waiting and
cancelling. Each task runs DIR/slurm/task.sh, which runs the point itself
from the settings saved in the sweep directory: nothing needs the
submitting machine once the array is queued.
"""
from __future__ import annotations

import json
import os
import shlex
import shutil
import subprocess
import time
from typing import Any

from .sweep_run import read_json, write_atomically

# Array task states that are still in the queue, by squeue's long names.
RUNNING_STATES = ("RUNNING", "COMPLETING", "CONFIGURING", "STAGE_OUT", "SIGNALING")
SUBMISSIONS = "submissions.json"
# Slurm's default MaxArraySize is 1001: array indices up to 1000.
DEFAULT_MAX_ARRAY = 1000


class SlurmError(Exception):
    """Slurm is missing, not reachable or refused a job: exit status 1."""


def command(name: str) -> str:
    found = shutil.which(name)
    if found is None:
        raise SlurmError(f"no {name} on PATH: Slurm's client commands are not installed here "
                         "(Debian: apt-get install slurm-client), or run on the cluster's "
                         "login node")
    return found


def call(words: list[str], timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """A Slurm command; SlurmError when it is missing or does not answer."""
    words = [command(words[0])] + words[1:]
    try:
        return subprocess.run(words, capture_output=True, text=True, timeout=timeout,
                              stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        raise SlurmError(f"{os.path.basename(words[0])} did not answer within {timeout:g} s: "
                         "Slurm is not reachable (is slurmctld up?)") from None


def check_reachable() -> None:
    """sbatch and squeue exist and the controller answers."""
    command("sbatch")
    done = call(["sinfo", "-h", "-o", "%P %a"])
    if done.returncode != 0:
        said = "; ".join(line.strip() for line in (done.stderr or done.stdout).splitlines()
                         if line.strip())
        raise SlurmError(f"Slurm is not reachable: sinfo exited with {done.returncode}: "
                         f"{said} (is slurmctld running, and SLURM_CONF, if set, right?)")


def sbatch_options(slurm: dict[str, Any], ranks: int) -> list[str]:
    """The per-task resources of a point: tasks (MPI ranks of a soft-sphere
    point), cores per task, and the partition, account, time and memory."""
    words = [f"--{flag}={slurm[key]}" for key, flag in (
        ("partition", "partition"), ("account", "account"), ("qos", "qos"),
        ("time", "time"), ("mem", "mem")) if key in slurm]
    words += [f"--ntasks={slurm.get('ntasks', ranks)}",
              f"--cpus-per-task={slurm.get('cpus_per_task', 1)}"]
    return words + list(slurm.get("options", []))


def write_scripts(out: str, python: str, launcher: str, build: str) -> tuple[str, str]:
    """DIR/slurm/task.sh (one point per array task, the point being line
    SLURM_ARRAY_TASK_ID + 1 of the list file it is given) and
    DIR/slurm/table.sh (the table of the done points)."""
    directory = os.path.join(out, "slurm")
    os.makedirs(os.path.join(directory, "logs"), exist_ok=True)
    q = shlex.quote
    head = ("#!/bin/sh\n# Written by annulus-sweep (docs/annulus_sweep.rst) for the sweep in "
            f"this directory's parent;\n# the settings are in its plan.json and sweep.json.\n"
            f"export ANNULUS_BUILD_DIR={q(build)}\n")
    task = (head + "# One point per array task: line SLURM_ARRAY_TASK_ID + 1 of the list file "
            "$1.\n" + f"exec {q(python)} {q(launcher)} task {q(out)} \"$1\" "
            "\"${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}\"\n")
    table = head + f"exec {q(python)} {q(launcher)} table {q(out)}\n"
    paths = os.path.join(directory, "task.sh"), os.path.join(directory, "table.sh")
    for path, text in zip(paths, (task, table)):
        write_atomically(path, text)
        os.chmod(path, 0o755)
    return paths


def submissions(out: str) -> list[dict[str, Any]]:
    found = read_json(os.path.join(out, "slurm", SUBMISSIONS))
    return found.get("submissions", []) if found else []


def sbatch(words: list[str]) -> str:
    """Submit; the job id."""
    done = call(["sbatch", "--parsable"] + words)
    if done.returncode != 0:
        raise SlurmError(f"sbatch refused the job (exit {done.returncode}): "
                         f"{done.stderr.strip() or done.stdout.strip()}")
    job = done.stdout.strip().split(";")[0]
    if not job.isdigit():
        raise SlurmError(f"sbatch printed no job id (got '{done.stdout.strip()}')")
    return job


def submit(out: str, names: list[str], slurm: dict[str, Any], ranks: int,
           extra: list[str], throttle: int | None, scripts: tuple[str, str]) -> \
        list[dict[str, Any]]:
    """The points as job arrays (one per max_array points), then the table
    job that runs after them; the submissions, also recorded in
    DIR/slurm/submissions.json."""
    directory = os.path.join(out, "slurm")
    done = submissions(out)
    job_name = slurm.get("job_name", "annulus-sweep-" + os.path.basename(out))
    size = slurm.get("max_array", DEFAULT_MAX_ARRAY)
    throttle = throttle if throttle is not None else slurm.get("throttle")
    common = [f"--chdir={out}"] + sbatch_options(slurm, ranks) + extra
    made = []
    for first in range(0, len(names), size):
        chunk = names[first:first + size]
        number = len(done) + len(made) + 1
        listing = os.path.join(directory, f"points-{number}.txt")
        write_atomically(listing, "\n".join(chunk) + "\n")
        array = f"0-{len(chunk) - 1}" + (f"%{throttle}" if throttle else "")
        words = [f"--job-name={job_name}", f"--array={array}",
                 f"--output={directory}/logs/%A_%a.out"] + common + [scripts[0], listing]
        job = sbatch(words)
        made.append({"number": number, "job": job, "array": array, "list": listing,
                     "points": chunk, "submitted": time.strftime("%Y-%m-%d %H:%M:%S"),
                     "sbatch": words})
        record(out, done + made)
    if slurm.get("table_job", True):
        words = [f"--job-name={job_name}-table", "--dependency=afterany:"
                 + ":".join(m["job"] for m in made), f"--output={directory}/logs/table-%j.out",
                 f"--chdir={out}", "--ntasks=1"] + [
            f"--{k}={slurm[k]}" for k in ("partition", "account", "qos") if k in slurm] + [
            scripts[1]]
        made[-1]["table_job"] = sbatch(words)
        record(out, done + made)
    return made


def record(out: str, entries: list[dict[str, Any]]) -> None:
    write_atomically(os.path.join(out, "slurm", SUBMISSIONS),
                     json.dumps({"submissions": entries}, indent=1) + "\n")


def queued(jobs: list[str]) -> dict[tuple[str, str], str]:
    """The array tasks of these jobs still in the queue: (job, index) -> state
    (PENDING, RUNNING, ...); a job without an index (the table job) as
    (job, '')."""
    if not jobs:
        return {}
    # %F: the array's job id (a job's own id outside an array), %K: the
    # array index (N/A outside an array), %T: the state.
    done = call(["squeue", "-h", "-r", "-u", str(os.getuid()), "-o", "%F|%K|%T"])
    if done.returncode != 0:
        raise SlurmError(f"Slurm is not reachable: squeue exited with {done.returncode}: "
                         f"{done.stderr.strip()}")
    found = {}
    for line in done.stdout.splitlines():
        parts = line.strip().split("|")
        if len(parts) == 3 and parts[0] in jobs:
            found[(parts[0], parts[1] if parts[1].isdigit() else "")] = parts[2]
    return found


def indices(text: str) -> list[str]:
    """The array indices of a task list: 3, [0-3%2], 2-3, 1,4-6:2 (the
    record of tasks that never started)."""
    out = []
    for part in text.strip("[]").split("%")[0].split(","):
        span, _, step = part.partition(":")
        first, _, last = span.partition("-")
        if not first.isdigit() or not (last or first).isdigit() or not (step or "1").isdigit():
            return []
        out += [str(i) for i in range(int(first), int(last or first) + 1, int(step or 1))]
    return out


def ended(jobs: list[str]) -> dict[tuple[str, str], str]:
    """The final states of ended array tasks: (job, index) -> 'STATE exit
    CODE', from sacct, or from scontrol for the jobs the controller still
    remembers (without accounting); empty when neither knows."""
    if not jobs:
        return {}
    found = {}
    done = call(["sacct", "-n", "-P", "-X", "-j", ",".join(jobs), "-o",
                 "JobID,State,ExitCode"]) if shutil.which("sacct") else None
    if done is not None and done.returncode == 0:
        for line in done.stdout.splitlines():
            parts = line.strip().split("|")
            if len(parts) == 3 and "_" in parts[0]:
                job, index = parts[0].split("_", 1)
                for i in indices(index):
                    found[(job, i)] = f"{parts[1]} exit {parts[2]}"
        return found
    for job in jobs:
        shown = call(["scontrol", "-o", "show", "job", job])
        if shown.returncode != 0:
            continue
        for line in shown.stdout.splitlines():
            fields = dict(w.split("=", 1) for w in line.split() if "=" in w)
            if fields.get("ArrayJobId") == job:
                for i in indices(fields.get("ArrayTaskId", "")):
                    found[(job, i)] = (f"{fields.get('JobState', '?')} exit "
                                       f"{fields.get('ExitCode', '?')}")
    return found


def wait(jobs: list[str], poll: float, say: Any) -> None:
    """Until no task of these jobs is in the queue."""
    last = None
    while True:
        left = queued(jobs)
        if not left:
            return
        running = sum(s in RUNNING_STATES for s in left.values())
        text = f"waiting: {running} running, {len(left) - running} pending"
        if text != last:
            say(text)
            last = text
        time.sleep(poll)


def cancel(jobs: list[str]) -> str:
    """scancel the jobs; what scancel said."""
    done = call(["scancel"] + jobs)
    if done.returncode != 0:
        raise SlurmError(f"scancel exited with {done.returncode}: {done.stderr.strip()}")
    return done.stderr.strip()
