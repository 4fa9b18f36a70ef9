#!/usr/bin/python3
"""Benchmark (not a test): error of the soft-sphere model against run time.

For one scene, sweeps the grain-grain contact time t_c and the timestep
(t_c / S) of the soft spheres (LAMMPS with the plugin, Hooke contacts), runs
each point with tools/annulus-crosscheck against a long hard-sphere
reference of the reference engine (the same reference at every point: same
seed and state), and tabulates the error of eta(z) and T_z(z) (relative L2
difference to the reference) with the noise level of that difference, and
the wall time per simulated second. Writes DIR/table.txt and, with
python3-matplotlib, DIR/error_vs_runtime.png (log-log), with the reference
engine's own point (its run time, and the noise level of its profiles).

    bench/runtime_error/sweep.py SCENE DIR [--contact-times 1e-3,3e-4,...]
        [--steps 10,20,50,100] [--averaging '{periods: 50}']
        [--reference '{periods: 1000}'] [--equilibration '{periods: 100}']
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "annulus-crosscheck")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--contact-times", default="1e-3,3e-4,1e-4,3e-5,1e-5")
    p.add_argument("--steps", default="10,20,50,100")
    p.add_argument("--averaging", default="{periods: 50}")
    p.add_argument("--reference", default="{periods: 1000}")
    p.add_argument("--equilibration", default="{periods: 100}")
    p.add_argument("--block", default="50")
    p.add_argument("--replot", action="store_true",
                   help="redraw the table and the plot from DIR/points.json without running")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    points = os.path.join(args.out, "points.json")
    if args.replot:
        with open(points) as f:
            rows = json.load(f)
        write_table(args, rows)
        plot(args, rows)
        return 0
    common = ["--set", f"run.equilibration={args.equilibration}",
              "--set", f"run.averaging={args.averaging}", "--set", f"binning.block={args.block}",
              "--set", "binning.dr=1", "--set", "binning.dz=1",
              "--set", "output.log_interval={periods: 2.5}",
              "--reference-averaging", args.reference]
    rows = []
    for t_c in [float(x) for x in args.contact_times.split(",")]:
        for steps in [float(x) for x in args.steps.split(",")]:
            point = os.path.join(args.out, f"tc{t_c:g}-s{steps:g}")
            done = subprocess.run([TOOL, args.scene, "--out", point, "--contact-time", repr(t_c),
                                   "--steps-per-contact", repr(steps)] + common,
                                  capture_output=True, text=True)
            if done.returncode != 0:
                rows.append({"t_c": t_c, "steps": steps, "failed": done.stderr.strip()[-300:]})
                print(f"t_c {t_c:g} steps {steps:g}: failed", flush=True)
                continue
            with open(os.path.join(point, "report.json")) as f:
                r = json.load(f)
            fields = {c["name"]: c for c in r["fields"]}
            row = {"t_c": t_c, "steps": steps,
                   "eta_z": fields["eta(z)"]["l2"], "eta_z_noise": fields["eta(z)"]["l2_error"],
                   "T_z": fields["T_z(z)"]["l2"], "T_z_noise": fields["T_z(z)"]["l2_error"],
                   "soft_time": r["run_time_per_simulated_second"]["soft"],
                   "hard_time": r["run_time_per_simulated_second"]["hard"],
                   "work_z": z_score(r, "work")}
            rows.append(row)
            print(f"t_c {t_c:g} steps {steps:g}: eta(z) {row['eta_z']:.3g} "
                  f"(noise {row['eta_z_noise']:.2g}), T_z(z) {row['T_z']:.3g} "
                  f"(noise {row['T_z_noise']:.2g}), {row['soft_time']:.3g} s per simulated s",
                  flush=True)
    with open(points, "w") as f:
        json.dump(rows, f, indent=1)
    write_table(args, rows)
    plot(args, rows)
    return 0


def z_score(report, term):
    (a, ea), (b, eb) = report["power"]["soft"][term], report["power"]["hard"][term]
    return (a - b) / math.hypot(ea, eb)


def write_table(args, rows):
    lines = [f"# soft spheres (Hooke) against a hard-sphere reference: {args.scene}",
             f"# averaging {args.averaging} (soft), {args.reference} (reference), after "
             f"{args.equilibration}; errors are relative L2 differences of the profiles",
             f"{'t_c [s]':>9} {'steps':>6} {'dt [s]':>9} {'eta(z)':>8} {'noise':>7} "
             f"{'T_z(z)':>8} {'noise':>7} {'work z':>7} {'s per sim s':>12}"]
    for r in rows:
        if "failed" in r:
            lines.append(f"{r['t_c']:>9.3g} {r['steps']:>6g}  failed: {r['failed']}")
            continue
        lines.append(f"{r['t_c']:>9.3g} {r['steps']:>6g} {r['t_c'] / r['steps']:>9.3g} "
                     f"{r['eta_z']:>8.3g} {r['eta_z_noise']:>7.2g} {r['T_z']:>8.3g} "
                     f"{r['T_z_noise']:>7.2g} {r['work_z']:>7.2g} {r['soft_time']:>12.4g}")
    good = [r for r in rows if "failed" not in r]
    if good:
        lines.append(f"reference engine: {good[0]['hard_time']:.4g} s per simulated s")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "table.txt"), "w") as f:
        f.write(text)
    print(text)


def plot(args, rows):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    good = [r for r in rows if "failed" not in r]
    if not good:
        return
    fig, ax = plt.subplots(figsize=(7, 5), layout="constrained")
    for t_c in sorted({r["t_c"] for r in good}):
        pts = sorted((r for r in good if r["t_c"] == t_c), key=lambda r: r["soft_time"])
        ax.plot([r["soft_time"] for r in pts], [max(r["eta_z"], r["T_z"]) for r in pts], "o-",
                label=f"soft, $t_c$ = {t_c:g} s")
        for r in pts:
            ax.annotate(f"{r['steps']:g}", (r["soft_time"], max(r["eta_z"], r["T_z"])),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    noise = sorted(max(r["eta_z_noise"], r["T_z_noise"]) for r in good)[len(good) // 2]
    ax.axhline(noise, color="grey", ls="--", lw=1,
               label=f"noise level of the differences (median {noise:.2g})")
    ax.plot([good[0]["hard_time"]], [max(good[0]["eta_z_noise"], good[0]["T_z_noise"])], "k*",
            ms=12, label="reference engine (at the noise level)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time per simulated second [s]")
    ax.set_ylabel(r"error: max of L2 differences of $\eta(z)$, $T_z(z)$")
    ax.set_title(f"{os.path.basename(args.scene)}: soft spheres against hard spheres\n"
                 "(labels: steps per contact)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.12), ncol=3,
              frameon=False)
    fig.savefig(os.path.join(args.out, "error_vs_runtime.png"), dpi=120)


if __name__ == "__main__":
    sys.exit(main())
