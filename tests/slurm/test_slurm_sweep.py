#!/usr/bin/python3
"""tools/annulus-sweep on a real Slurm cluster: a single-node cluster on
this machine (Debian's slurm-wlm and munge: munged, slurmctld and slurmd on
localhost with a generated slurm.conf in WORK_DIR, free ports, no cgroups:
proctrack/linuxproc, task/none, select/cons_tres), started and stopped by
the test, and a sweep of four short four-layer points (restitution.inner
0.2, 1.0 by restitution.outer 0.6, 1.0; 50 drive periods of equilibration,
300 of averaging, about 4 s of CPU each).

1. The sweep runs locally (-j 2): the reference table.
2. The same sweep file is submitted with --backend slurm --throttle 2: a
   job array of four tasks, two at once, and a table job after it. While
   the first tasks run, status counts the four points as running, pending
   or done, and one running task is cancelled (scancel JOB_INDEX) mid-run.
3. Once the queue is empty: status shows that point failed (the task's
   state from scontrol, CANCELLED, and its failed.json: terminated by
   signal 15) and the three others done; the point has no result.json; the
   table job wrote the table naming it missing. With a controller that does
   not answer, status is a clear error.
4. resume --wait resubmits only that point (an array of one task, with the
   same throttle), and the four points are done.
5. The Slurm results are the local ones: results.txt the same but for the
   run times (cpu_s, wall_s), results.json's points the same but for those.
6. stop on a fresh submission cancels its jobs: the queue empties and every
   point is failed (cancelled).

Skipped (exit 77) with a message only where Slurm cannot run: its programs
are not installed (.ci/run installs Debian's slurm-wlm and munge), the test
is not root (slurmd runs as root), or the daemons do not come up (their
logs are printed).

    test_slurm_sweep.py TOOL BUILD_DIR SCENE WORK_DIR    (SCENE: phase_map_four_layers.yaml)
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from typing import Any

SKIP = 77
PROGRAMS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel",
            "scontrol")
POINTS = 4
failures: list[str] = []


def check(ok: bool, what: str, detail: str = "") -> bool:
    print(("ok   " if ok else "FAIL ") + what + ("" if ok or not detail else "\n" + detail),
          flush=True)
    if not ok:
        failures.append(what)
    return ok


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def tail(path: str, lines: int = 15) -> str:
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return "(no file)\n"


class Cluster:
    """munged, slurmctld and slurmd of a one-node cluster in directory."""

    def __init__(self, directory: str) -> None:
        self.dir = directory
        self.host = socket.gethostname().split(".")[0]
        self.node = "annulus-node"
        self.conf = os.path.join(directory, "slurm.conf")
        self.socket = os.path.join(directory, "munge", "munge.socket")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.pids = {name: os.path.join(directory, f"{name}.pid")
                     for name in ("munged", "slurmctld", "slurmd")}

    def config(self, port: int, node_port: int, extra: str = "") -> str:
        d = self.dir
        return f"""ClusterName=annulustest
SlurmctldHost={self.host}(127.0.0.1)
SlurmctldPort={port}
SlurmdPort={node_port}
AuthType=auth/munge
AuthInfo=socket={self.socket}
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={self.pids['slurmctld']}
SlurmdPidFile={self.pids['slurmd']}
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
KillWait=5
MinJobAge=600
InactiveLimit=0
{extra}NodeName={self.node} NodeAddr=127.0.0.1 CPUs={os.cpu_count() or 1} State=UNKNOWN
PartitionName=test Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
"""

    def start(self) -> str | None:
        """Start the daemons; None when the node is idle, else why not."""
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.dir, sub), mode=0o700, exist_ok=True)
        key = os.path.join(self.dir, "munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        self.port, self.node_port = free_port(), free_port()
        with open(self.conf, "w") as f:
            f.write(self.config(self.port, self.node_port))
        log = os.path.join(self.dir, "log")
        commands = [
            ("munged", [program("munged"), "-f", f"--key-file={key}", f"--socket={self.socket}",
                        f"--pid-file={self.pids['munged']}", f"--log-file={log}/munged.log",
                        f"--seed-file={self.dir}/munge/seed"]),
            ("slurmctld", [program("slurmctld"), "-f", self.conf, "-i"]),
            ("slurmd", [program("slurmd"), "-f", self.conf, "-N", self.node])]
        for name, command in commands:
            done = subprocess.run(command, env=self.env, capture_output=True, text=True,
                                  timeout=60)
            if done.returncode != 0:
                return f"{name} exited with {done.returncode}: {done.stderr.strip()}"
        deadline = time.monotonic() + 40
        while time.monotonic() < deadline:
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env,
                                   capture_output=True, text=True, timeout=60).stdout.strip()
            if state == "idle":
                return None
            time.sleep(0.5)
        return f"the node is not idle after 40 s (sinfo: '{state}')"

    def logs(self) -> str:
        return "".join(f"--- {name}:\n{tail(os.path.join(self.dir, 'log', name))}"
                       for name in ("munged.log", "slurmctld.log", "slurmd.log"))

    def dead_env(self) -> dict[str, str]:
        """A configuration whose controller port nobody listens on."""
        path = os.path.join(self.dir, "dead.conf")
        with open(path, "w") as f:
            f.write(self.config(free_port(), free_port(), "MessageTimeout=2\n"))
        return dict(self.env, SLURM_CONF=path)

    def stop(self) -> None:
        """Cancel the cluster's jobs, then end the daemons the test started."""
        if os.path.exists(self.pids["slurmctld"]):
            subprocess.run(["scancel", "-u", str(os.getuid())], env=self.env,
                           capture_output=True, timeout=60)
        for name in ("slurmd", "slurmctld", "munged"):
            try:
                with open(self.pids[name]) as f:
                    pid = int(f.read().split()[0])
            except (OSError, ValueError, IndexError):
                continue
            end(pid)


def end(pid: int) -> None:
    """SIGTERM, and SIGKILL after 5 s."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            return
        for _ in range(50):
            if not os.path.exists(f"/proc/{pid}"):
                return
            time.sleep(0.1)


def program(name: str) -> str | None:
    """A program on PATH or in /usr/sbin (the daemons)."""
    found = shutil.which(name)
    if found is None and os.access(os.path.join("/usr/sbin", name), os.X_OK):
        found = os.path.join("/usr/sbin", name)
    return found


def why_not() -> str | None:
    """Why Slurm cannot run here, or None."""
    missing = [p for p in PROGRAMS if program(p) is None]
    if missing:
        return (f"Slurm is not installed ({', '.join(missing)} missing; as root: apt-get "
                "install slurm-wlm munge, which .ci/run does)")
    if os.geteuid() != 0:
        return "the test starts slurmd, which runs as root; run it as root"
    return None


def run(tool: str, args: list[str], env: dict[str, str],
        timeout: float = 240) -> subprocess.CompletedProcess[str]:
    done = subprocess.run([tool] + args, env=env, capture_output=True, text=True,
                          timeout=timeout)
    print(f"$ annulus-sweep {' '.join(args)}  (exit {done.returncode})\n{done.stdout}"
          f"{done.stderr}", flush=True)
    return done


def status(tool: str, out: str, env: dict[str, str]) -> dict[str, Any]:
    done = subprocess.run([tool, "status", out, "--json"], env=env, capture_output=True,
                          text=True, timeout=120)
    return json.loads(done.stdout)["points"] if done.returncode == 0 else {}


def queue(env: dict[str, str]) -> list[str]:
    done = subprocess.run(["squeue", "-h", "-r", "-o", "%i %T"], env=env,
                          capture_output=True, text=True, timeout=60)
    return done.stdout.split("\n") if done.stdout.strip() else []


def kill_one(tool: str, out: str, env: dict[str, str]) -> str | None:
    """2. Cancel a task whose point is running (its attempt.json written, no
    result yet); the point's name."""
    deadline = time.monotonic() + 60
    counted = False
    while time.monotonic() < deadline:
        for name in sorted(os.listdir(os.path.join(out, "points"))):
            point = os.path.join(out, "points", name)
            attempt = os.path.join(point, "attempt.json")
            if not os.path.exists(attempt) or os.path.exists(os.path.join(point,
                                                                          "result.json")):
                continue
            with open(attempt) as f:
                task = json.load(f)
            if not counted:
                states = [s["state"] for s in status(tool, out, env).values()]
                check(len(states) == POINTS and "running" in states and
                      all(s in ("running", "pending", "done") for s in states),
                      f"status while the array runs: {states}")
                counted = True
            subprocess.run(["scancel", f"{task['job']}_{task['task']}"], env=env, timeout=60)
            print(f"cancelled task {task['job']}_{task['task']} (point {name}) mid-run")
            return name if not os.path.exists(os.path.join(point, "result.json")) else None
        time.sleep(0.05)
    return None


def drain(env: dict[str, str], seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if not queue(env):
            return True
        time.sleep(0.5)
    return False


def rows(path: str) -> tuple[list[str], list[list[str]]]:
    """A results.txt: its header lines and its rows without the run times."""
    with open(path) as f:
        lines = f.read().splitlines()
    return ([line for line in lines if line.startswith("#")],
            [line.split()[:-2] for line in lines if line and not line.startswith("#")])


def without_times(path: str) -> list[dict[str, Any]]:
    with open(path) as f:
        points = json.load(f)["points"]
    return [{k: v for k, v in p.items() if k not in ("cpu_s", "wall_s")} for p in points]


def check_killed(tool: str, out: str, killed: str, cluster: Cluster) -> None:
    """3. The cancelled point: failed, without a result; the others done."""
    states = status(tool, out, cluster.env)
    got = {n: s["state"] for n, s in states.items()}
    check(got.get(killed) == "failed" and list(got.values()).count("done") == POINTS - 1,
          f"status after the cancel: {killed} failed, the others done", str(states))
    detail = states.get(killed, {}).get("detail", "")
    check("CANCELLED" in detail and "terminated by signal 15" in detail,
          f"the failed point's detail names the cancel: '{detail}'")
    point = os.path.join(out, "points", killed)
    check(not os.path.exists(os.path.join(point, "result.json")) and
          os.path.exists(os.path.join(point, "failed.json")),
          "the cancelled point has no result.json and a failed.json")
    table = os.path.join(out, "results.txt")
    header = rows(table)[0] if os.path.exists(table) else []
    check(f"# missing: {killed}" in header, "the table job wrote the table without the "
          "cancelled point", "\n".join(header))
    dead = subprocess.run([tool, "status", out], env=cluster.dead_env(), capture_output=True,
                          text=True, timeout=120)
    check(dead.returncode == 1 and "Slurm is not reachable: squeue" in dead.stderr,
          "status with a controller that does not answer: a clear error", dead.stderr)


def sweep_file(work: str, scene: str) -> str:
    path = os.path.join(work, "slurm-test.yaml")
    with open(path, "w") as f:
        f.write(f"""# The sweep of tests/slurm/test_slurm_sweep.py.
scene: {scene}
seed: 1
set:
  run.equilibration: {{periods: 50}}
  run.averaging: {{periods: 300}}
  binning.block: 100
  output.log_interval: {{periods: 10}}
grid:
  restitution.inner: [0.2, 1.0]
  restitution.outer: [0.6, 1.0]
""")
    return path


def checks(tool: str, build: str, scene: str, work: str, cluster: Cluster) -> None:
    env = dict(cluster.env, ANNULUS_BUILD_DIR=build)
    path = sweep_file(work, scene)
    local, remote = os.path.join(work, "local"), os.path.join(work, "slurm")
    start = time.monotonic()
    check(run(tool, ["run", path, "--out", local, "-j", "2"], env).returncode == 0,
          "1. the local sweep")
    print(f"local sweep: {time.monotonic() - start:.1f} s")
    start = time.monotonic()
    done = run(tool, ["run", path, "--out", remote, "--backend", "slurm", "--throttle", "2"],
               env)
    if not check(done.returncode == 0 and "--array=0-3%2" in done.stdout,
                 "2. submitted as a job array of 4 tasks, 2 at once"):
        return
    killed = kill_one(tool, remote, env)
    if not check(killed is not None, "2. a task cancelled while its point ran"):
        return
    check(drain(env, 150), "the queue empties", "\n".join(queue(env)))
    check_killed(tool, remote, killed, cluster)
    again = run(tool, ["resume", remote, "--wait", "--poll", "1"], env)
    check(again.returncode == 0 and "1 to submit" in again.stdout and
          "submitted 1 point as job array" in again.stdout and "(--array=0-0%2)" in again.stdout,
          "4. resume submits the cancelled point alone, with the same throttle")
    states = status(tool, remote, env)
    check([s["state"] for s in states.values()] == ["done"] * POINTS and not os.path.exists(
        os.path.join(remote, "points", killed, "failed.json")), "4. all points done", str(states))
    print(f"Slurm sweep with the cancel and the resume: {time.monotonic() - start:.1f} s")
    (head_l, rows_l), (head_s, rows_s) = (rows(os.path.join(d, "results.txt"))
                                          for d in (local, remote))
    check(len(rows_l) == POINTS and rows_l == rows_s and head_l == head_s,
          "5. the Slurm table is the local one (run times aside)",
          "\n".join(map(" ".join, rows_l + ["---"] + rows_s)))
    check(without_times(os.path.join(local, "results.json")) ==
          without_times(os.path.join(remote, "results.json")),
          "5. results.json: the same points (run times aside)")
    check_stop(tool, path, os.path.join(work, "stopped"), env)


def check_stop(tool: str, path: str, out: str, env: dict[str, str]) -> None:
    """6. stop cancels a whole sweep: its tasks leave the queue, its points
    are failed (resume would submit them all)."""
    done = run(tool, ["run", path, "--out", out, "--backend", "slurm", "--throttle", "2"], env)
    stopped = run(tool, ["stop", out], env)
    check(done.returncode == 0 and stopped.returncode == 0 and
          "cancelled the jobs" in stopped.stdout, "6. stop cancels the sweep's jobs")
    check(drain(env, 60), "6. the stopped sweep's tasks leave the queue", "\n".join(queue(env)))
    states = status(tool, out, env)
    check(len(states) == POINTS and all(s["state"] == "failed" and "CANCELLED" in s["detail"]
                                        for s in states.values()),
          "6. after stop, every point is failed (cancelled)", str(states))


def main() -> int:
    tool, build, scene, work = (os.path.abspath(a) for a in sys.argv[1:5])
    reason = why_not()
    if reason is not None:
        print(f"SKIPPED: {reason}")
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cluster = Cluster(os.path.join(work, "cluster"))
    try:
        problem = cluster.start()
        if problem is not None:
            print(f"SKIPPED: Slurm does not start here: {problem}\n{cluster.logs()}")
            return SKIP
        print(f"a one-node Slurm cluster on ports {cluster.port}, {cluster.node_port}")
        checks(tool, build, scene, work, cluster)
    finally:
        cluster.stop()
    if failures:
        print(cluster.logs())
    print("Slurm sweep test: " + ("all checks passed" if not failures else
                                  f"{len(failures)} check(s) failed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
