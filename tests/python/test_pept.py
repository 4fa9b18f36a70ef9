#!/usr/bin/python3
"""Virtual PEPT (tools/annulus/pept.py, docs/annulus_pept.rst) on synthetic
trajectories whose answers are known, with tolerances from theory or from
the measured error bars:

1. the emulator: with no error and the trajectory's own sampling it gives
   the positions back exactly (through a written file); its position error
   has the requested standard deviation (chi-square bound, every axis);
   random gaps have the requested mean (3 standard errors); the same seed
   gives the same file; smearing averages a parabola as theory says
   (-g w^2 / 24) and leaves a straight line alone;
2. the analysis of independent straight flights (Maxwellian velocities
   with a drift): without position error the MSD fit gives each flight's
   own <v^2> to rounding, the windowed velocity the drift, Tf the variance;
   with a position error the fitted intercept removes it (within 4 block
   errors), a known error removes it too, and the uncorrected lag-1
   estimate is biased by 2 s^2 / tau^2 (within 4 block errors);
3. the analysis of a ballistic tracer under gravity between the annulus'
   walls and its base, its velocity redrawn at random times: the occupancy
   packing fraction against the exact barometric one (chi^2 per bin and of
   eta(z)), a mean flow of zero, and the MSD temperature away from the
   walls against T times the theory's bias of the short-lag fit; a
   deterministic triangle wave against its exact uniform occupancy;
4. bad trajectory files: InputError naming the file and the line;
5. tools/annulus-pept: the field files it writes are read by
   annulus.read_fields and compared by crosscheck.field_comparisons, drawn
   by annulus-plot; bad options exit with 2, bad input with 1, and neither
   writes anything.

    test_pept.py [WORK_DIR]     (default: a new temporary directory)
"""
from __future__ import annotations

import copy
import math
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(REPO, "tools"), os.path.join(REPO, "tests", "support")]
from checks import Checks  # noqa: E402  (the scripts' tally of checks)
import annulus  # noqa: E402
from annulus import crosscheck, pept, plot  # noqa: E402
import numpy as np  # noqa: E402

TOOL = os.path.join(REPO, "tools", "annulus-pept")
SIGMA, G = 0.005, 9.81
R_I, R_O = 0.0175, 0.0725    # the monolayer's walls



def trajectory(t: np.ndarray, x: np.ndarray, ids: np.ndarray | None = None,
               **header: object) -> pept.Trajectory:
    values = dict(radii=(R_I, R_O), grains=661, diameter=SIGMA, interval=float(t[1] - t[0]),
                  source="synthetic", path="synthetic")
    values.update(header)
    return pept.Trajectory(time=t, ids=np.zeros(len(t), dtype=np.int64) if ids is None else ids,
                           position=x, **values)


def chi2_quantile(p: float, k: int) -> float:
    """The chi-square quantile (Wilson-Hilferty; k large)."""
    z = {1e-4: -3.719, 1 - 1e-4: 3.719}[p]
    return k * (1.0 - 2.0 / (9 * k) + z * math.sqrt(2.0 / (9 * k))) ** 3


# --------------------------------------------------------------------------
# Synthetic processes
# --------------------------------------------------------------------------

def billiard(duration: float, dt: float, v2: float, rate: float,
             seed: int) -> tuple[np.ndarray, ...]:
    """A grain centre in flight under gravity between specular walls at
    r = R_I + sigma/2 and R_O - sigma/2 and a base at z = sigma/2, its
    velocity redrawn from a Maxwellian (<v_k^2> = v2) at Poisson times of
    the given rate; sampled every dt. Its stationary state (drawn for the
    start) is uniform over the annulus' area, barometric in z with scale
    v2 / g, Maxwellian: the density and temperature are exact."""
    rng = np.random.default_rng(seed)
    ra, rb, zmin, sd = R_I + SIGMA / 2, R_O - SIGMA / 2, SIGMA / 2, math.sqrt(v2)
    r, phi = math.sqrt(rng.uniform(ra ** 2, rb ** 2)), rng.uniform(0.0, 2.0 * math.pi)
    p = np.array([r * math.cos(phi), r * math.sin(phi), zmin + rng.exponential(v2 / G)])
    v = rng.normal(0.0, sd, 3)
    n = int(round(duration / dt)) + 1
    out = np.empty((n, 3))
    t, k, kick = 0.0, 0, rng.exponential(1.0 / rate)
    while k < n:
        a, b = v[0] ** 2 + v[1] ** 2, p[0] * v[0] + p[1] * v[1]
        c_out, c_in = p[0] ** 2 + p[1] ** 2 - rb ** 2, p[0] ** 2 + p[1] ** 2 - ra ** 2
        s_out = (-b + math.sqrt(max(b * b - a * c_out, 0.0))) / a
        s_in = (-b - math.sqrt(b * b - a * c_in)) / a if b < 0 and b * b > a * c_in else math.inf
        s_base = (v[2] + math.sqrt(v[2] ** 2 + 2 * G * max(p[2] - zmin, 0.0))) / G
        times = (s_out, s_in, s_base, kick - t)
        event = int(np.argmin(times))
        s = times[event]
        last = min(n, int(math.ceil((t + s) / dt - 1e-12)))
        if last > k:
            u = np.arange(k, last) * dt - t
            out[k:last] = p + np.outer(u, v)
            out[k:last, 2] -= 0.5 * G * u ** 2
            k = last
        p = p + v * s
        p[2] -= 0.5 * G * s * s
        v[2] -= G * s
        t += s
        if event == 3:    # the velocity redrawn
            v = rng.normal(0.0, sd, 3)
            kick = t + rng.exponential(1.0 / rate)
        elif event == 2:    # the base
            p[2], v[2] = zmin, abs(v[2])
        else:    # a wall: specular
            normal = p[:2] / math.hypot(p[0], p[1])
            v[:2] -= 2.0 * (v[:2] @ normal) * normal
    return np.arange(n) * dt, out


def exact_fractions(grid: pept.Grid, v2: float) -> np.ndarray:
    """The billiard's time fraction in each bin (flat)."""
    ra, rb, zmin, scale = R_I + SIGMA / 2, R_O - SIGMA / 2, SIGMA / 2, v2 / G
    r2 = np.clip(grid.r_edges() ** 2, ra ** 2, rb ** 2)
    radial = np.diff(r2) / (rb ** 2 - ra ** 2)
    z = grid.z_lo + grid.dz * np.arange(grid.nz + 1)
    above = np.exp(-(np.maximum(z, zmin) - zmin) / scale)
    return np.outer(-np.diff(above), radial).ravel()


def fit_bias(rate: float, dt: float, lags: int) -> float:
    """<v^2> of the short-lag fit a + b tau^2 over lags 1..lags (equal weights)
    of the MSD of a velocity redrawn at rate nu, 2 <v^2> (x - 1 + e^-x) / nu^2
    with x = nu tau, over the true <v^2>."""
    tau = dt * np.arange(1, lags + 1)
    x = rate * tau
    msd = 2.0 * (x - 1.0 + np.exp(-x)) / rate ** 2
    design = np.column_stack([np.ones_like(tau), tau ** 2])
    return float(np.linalg.lstsq(design, msd, rcond=None)[0][1])


def flights(count: int, samples: int, dt: float, v2: float, drift: float,
            seed: int) -> tuple[pept.Trajectory, np.ndarray]:
    """Independent straight flights of `samples` samples, velocities
    Maxwellian (<v_k^2> = v2) plus drift along z, starting near (0.3, 0, 0)
    m, one second apart (so that each is a segment of its own)."""
    rng = np.random.default_rng(seed)
    v = rng.normal(0.0, math.sqrt(v2), (count, 3))
    v[:, 2] += drift
    start = np.array([0.3, 0.0, 0.0]) + rng.uniform(-0.01, 0.01, (count, 3))
    u = np.arange(samples) * dt
    t = (np.arange(count)[:, None] * (samples * dt + 1.0) + u).ravel()
    x = (start[:, None, :] + v[:, None, :] * u[None, :, None]).reshape(-1, 3)
    return trajectory(t, x, interval=dt), v


# --------------------------------------------------------------------------
# 1. The emulator
# --------------------------------------------------------------------------

def check_emulator(check: Checks, work: str) -> None:
    # An exact record whose times are sums (not k dt): events on samples snap.
    t, x = billiard(20.0, 1e-3, 2 * G * SIGMA, 20.0, 11)
    t = 0.25 + np.cumsum(np.full(len(t), 1e-3)) - 1e-3
    exact = trajectory(t, x)
    pept.write_trajectory(exact, os.path.join(work, "exact.txt"))
    exact = pept.read_trajectory(os.path.join(work, "exact.txt"))
    same = pept.emulate(exact, 1e-3)
    check(np.array_equal(same.position, exact.position) and np.array_equal(same.time, exact.time),
          f"no error, the trajectory's interval: all {len(t)} positions and times exact")
    pept.write_trajectory(same, os.path.join(work, "same.txt"))
    back = pept.read_trajectory(os.path.join(work, "same.txt"))
    check(np.array_equal(back.position, exact.position), "... and through the written file")

    # A straight line: interpolation is exact, the residual is the error.
    n, dt, v0 = 200001, 1e-3, np.array([0.2, -0.1, 0.05])
    t = np.arange(n) * dt
    line = trajectory(t, np.array([0.04, 0.01, 0.02]) + np.outer(t, v0))
    errors = (2e-3, 1e-3, 3e-3)
    events = pept.emulate(line, 1.3e-3, random=True, position_error=errors, seed=5)
    residual = events.position - (np.array([0.04, 0.01, 0.02]) + np.outer(events.time, v0))
    k = len(residual)
    for axis, s in enumerate(errors):
        statistic = float(np.sum(residual[:, axis] ** 2) / s ** 2)
        lo, hi = chi2_quantile(1e-4, k), chi2_quantile(1 - 1e-4, k)
        check(lo < statistic < hi, f"position error {'xyz'[axis]} {s:g} m: sample sd "
              f"{math.sqrt(statistic / k) * s:.5g} m; chi^2 {statistic:.6g} within the two-sided "
              f"1e-4 bounds {lo:.6g} .. {hi:.6g} ({k} events)")
    gaps = np.diff(events.time)
    standard_error = gaps.std(ddof=1) / math.sqrt(len(gaps))
    check(abs(gaps.mean() - 1.3e-3) < 3 * standard_error,
          f"random gaps: mean {gaps.mean():.6g} s against 0.0013 s, |difference| < 3 standard "
          f"errors ({3 * standard_error:.2g} s); sd/mean {gaps.std() / gaps.mean():.4f} "
          "(exponential: 1)")
    paths = [os.path.join(work, f"seed{k}.txt") for k in range(3)]
    for path, seed in zip(paths, (7, 7, 8)):
        pept.write_trajectory(pept.emulate(exact, 1e-3, random=True, position_error=1e-3,
                                           seed=seed), path)
    data = [open(p, "rb").read() for p in paths]
    check(data[0] == data[1] and data[0] != data[2],
          "the same seed writes the same file, another seed another")
    check_smearing(check)


def check_smearing(check: Checks) -> None:
    """A parabola z = v t - g t^2 / 2 sampled every dt: the mean over a
    window w is the centre's value minus g w^2 / 24; the path between the
    samples (linear) adds at most g dt^2 / 8; x (linear) is unchanged."""
    dt, w = 1e-4, 0.01
    t = np.arange(20001) * dt
    x = np.column_stack([0.03 + 0.1 * t, np.zeros_like(t), 0.5 * t - 0.5 * G * t ** 2])
    events = pept.emulate(trajectory(t, x), 2.7e-3, smearing=w)
    te = events.time
    shift = events.position[:, 2] - (0.5 * te - 0.5 * G * te ** 2)
    worst = float(np.max(np.abs(shift + G * w ** 2 / 24)))
    check(worst <= G * dt ** 2 / 8 + 1e-12,
          f"smearing {w} s of a parabola: shift {shift.mean():.6g} m against -g w^2/24 = "
          f"{-G * w ** 2 / 24:.6g} m, within g dt^2/8 = {G * dt ** 2 / 8:.2g} m (worst "
          f"{worst:.2g})")
    check(float(np.max(np.abs(events.position[:, 0] - (0.03 + 0.1 * te)))) < 1e-12,
          "smearing leaves a straight line's positions")
    check(te.min() >= w / 2 - 1e-12 and te.max() <= t[-1] - w / 2 + 1e-12,
          "smeared events lie half a window inside the record")


# --------------------------------------------------------------------------
# 2. Straight flights: the MSD temperature and the velocity
# --------------------------------------------------------------------------

def one_bin(traj: pept.Trajectory, **options: object) -> pept.PeptFields:
    """The analysis with one bin holding every flight (pooled estimates)."""
    return pept.analyse(traj, r_range=(0.0, 1.0), z_range=(-1.0, 1.0), dr=1.0, dz=2.0,
                        band=(-100.0, 100.0), blocks=20, min_weight=10, **options)


def check_flights(check: Checks) -> None:
    dt, v2, drift = 1e-3, 0.1, 0.1
    traj, v = flights(4000, 50, dt, v2, drift, 3)
    f = one_bin(traj)
    m = f.settings.mass
    exact = {c: 0.5 * m * np.mean(v[:, k] ** 2) for k, c in ((0, "T2_x"), (2, "T2_z"))}
    for c, value in exact.items():
        check(math.isclose(f.values[c][0], value, rel_tol=1e-9),
              f"no error: {c} {f.values[c][0]:.10g} J is the flights' own 1/2 m <v^2> "
              f"{value:.10g} J")
    horizontal = 0.5 * m * np.mean(v[:, 0] ** 2 + v[:, 1] ** 2)
    check(math.isclose(f.values["T2_r"][0] + f.values["T2_theta"][0], horizontal, rel_tol=1e-9),
          "T2_r + T2_theta is the horizontal 1/2 m <v_x^2 + v_y^2>")
    check(math.isclose(f.values["v_z"][0], v[:, 2].mean(), rel_tol=1e-9),
          f"the windowed velocity v_z {f.values['v_z'][0]:.8g} m/s is the flights' mean "
          f"{v[:, 2].mean():.8g} (drift {drift})")
    check(math.isclose(f.values["Tf_z"][0], 0.5 * m * v[:, 2].var(), rel_tol=1e-6),
          "Tf_z is 1/2 m var(v_z): the drift's energy removed")
    check(math.isclose(f.values["r.T2_x"][0], f.values["T2_x"][0], rel_tol=1e-12),
          "the band profile of one bin is that bin's T2_x")
    # (Along r and theta the directions turn along a flight: a small intercept.)
    check(float(np.max(f.fitted_error[2:])) < 1e-7, "the MSD intercept gives no position "
          f"error along z and x ({np.max(f.fitted_error[2:]):.2g} m: rounding)")
    cubic = one_bin(traj, model="cubic")
    check(math.isclose(cubic.values["T2_z"][0], f.values["T2_z"][0], rel_tol=1e-6),
          "the cubic model: the same T2_z on exact ballistic data")
    check_position_error(check, traj, v, exact, dt)


def check_position_error(check: Checks, traj: pept.Trajectory, v: np.ndarray,
                         exact: dict[str, float], dt: float) -> None:
    s = 3e-4
    noisy = pept.emulate(traj, dt, position_error=s, seed=9)
    m = one_bin(noisy).settings.mass
    bias = 0.5 * m * 2 * s ** 2 / dt ** 2
    fitted, known = one_bin(noisy), one_bin(noisy, error=s)
    naive = one_bin(noisy, error=0.0, lags=1)
    for c in ("T2_x", "T2_z"):
        for label, f in (("fitted intercept", fitted), ("known error", known)):
            value, error = f.values[c][0], f.errors[c][0]
            check(abs(value - exact[c]) < 4 * error,
                  f"error {s:g} m, {label}: {c} / exact {value / exact[c]:.4f}, |difference| "
                  f"{abs(value - exact[c]) / error:.2f} block errors (< 4)")
        value, error = naive.values[c][0], naive.errors[c][0]
        check(abs(value - exact[c] - bias) < 4 * error and value - exact[c] > 10 * error,
              f"uncorrected lag-1 {c}: {value / exact[c]:.4f} x exact; bias "
              f"{(value - exact[c]) / bias:.4f} x 2 s^2/tau^2 (within "
              f"{abs(value - exact[c] - bias) / error:.2f} block errors)")
    fitted_s = fitted.fitted_error
    check(all(abs(e / s - 1) < 0.01 for e in fitted_s),
          "the intercept's position error " + " ".join(f"{e / s:.4f}" for e in fitted_s)
          + f" x {s:g} m (r, theta, z, x; within 1%)")


# --------------------------------------------------------------------------
# 3. The billiard under gravity and a triangle wave: occupancy, flow, T
# --------------------------------------------------------------------------

def exact_copy(f: pept.PeptFields, v2: float) -> pept.PeptFields:
    """f with the billiard's exact fields, errors 0."""
    e = copy.deepcopy(f)
    s = e.settings
    fraction = exact_fractions(s.grid, v2)
    T = 0.5 * s.mass * v2
    e.values["count"] = s.grains * fraction
    e.values["eta"] = e.values["count"] * math.pi * SIGMA ** 3 / 6 / s.grid.volumes()
    for name in e.values:
        if name.split(".")[-1].startswith("T"):
            e.values[name] = np.full_like(e.values[name], 3 * T if "iso" in name else T)
        elif name.split(".")[-1].startswith(("v_", "j_", "psi", "net_flux")):
            e.values[name] = np.zeros_like(e.values[name])
    rows = fraction.reshape(s.grid.nz, s.grid.nr).sum(axis=1)
    e.values["z.eta"] = s.grains * rows * math.pi * SIGMA ** 3 / 6 / (
        s.grid.ring_areas().sum() * s.grid.dz)
    e.errors = {k: np.zeros_like(v) for k, v in e.errors.items()}
    return e


def check_billiard(check: Checks, work: str) -> tuple[str, str]:
    v2, rate, dt = 2 * G * SIGMA, 20.0, 1e-3    # T* = 1/2 <v^2> / (g sigma) = 1
    t, x = billiard(600.0, dt, v2, rate, 5)
    path = os.path.join(work, "billiard.txt")
    pept.write_trajectory(trajectory(t, x), path)
    traj = pept.read_trajectory(path)
    f = pept.analyse(traj, sigma_units=True, dr=1.0, dz=1.0, z_range=(0.0, 10.0), blocks=20,
                     lags=3)
    measured, exact = os.path.join(work, "pept", "fields.txt"), os.path.join(work, "exact",
                                                                            "fields.txt")
    for target, fields in ((measured, f), (exact, exact_copy(f, v2))):
        os.makedirs(os.path.dirname(target), exist_ok=True)
        pept.write_fields(fields, target)
    a, b = annulus.read_fields(measured), annulus.read_fields(exact)
    check(True, f"read_fields reads the set ({a.nr} x {a.nz} bins, {int(a.reliable.sum())} "
          "reliable, FILE.z, FILE.r, FILE.rolls)")
    out, _, nbins = crosscheck.field_comparisons(a, b, np)
    for c in out:
        print(f"     {c['name']:<12} n {c['n']:>4} chi2 {c['chi2']:.3g} within 2 sigma "
              f"{c['within']} (L2 {c['l2']:.3g})")
        if c["name"] in ("eta(z)", "eta(r, z)", "v_r(r, z)", "v_z(r, z)"):
            check(0.5 < c["chi2"] < 1.8, f"{c['name']} against the exact field: chi^2 "
                  f"{c['chi2']:.3f} over {c['n']} values (20 blocks: 1.1 expected)")
    check_interior_temperature(check, traj, v2, rate, dt)
    again = pept.analyse(traj, like=exact, blocks=20, lags=3)
    check(np.array_equal(again.values["eta"], f.values["eta"]),
          "like=FILE takes that file's grid and units: the same fields")
    return path, exact


def check_interior_temperature(check: Checks, traj: pept.Trajectory, v2: float, rate: float,
                               dt: float) -> None:
    """Away from the walls and the base (no reflection within a pair), the
    fit over lags 1, 2 measures T times the theory's fit_bias."""
    f = pept.analyse(traj, r_range=(0.03, 0.06), z_range=(0.01, 0.02), dr=0.03, dz=0.01,
                     blocks=20, lags=2, min_weight=10)
    expected = 0.5 * f.settings.mass * v2 * fit_bias(rate, dt, 2)
    for c in ("T2_x", "T2_z", "T2_r", "T2_theta"):
        value, error = f.values[c][0], f.errors[c][0]
        check(abs(value - expected) < 4 * error,
              f"billiard interior {c}: {value / (0.5 * f.settings.mass * v2):.4f} T against "
              f"{expected / (0.5 * f.settings.mass * v2):.4f} T (fit bias), "
              f"{abs(value - expected) / error:.2f} block errors")


def check_triangle(check: Checks) -> None:
    """z sweeps the grid's height at constant speed (period 1 s, sampled
    every 1.37 ms): every row holds 1/nz of the time, to 2 dt / period."""
    dt, period = 1.37e-3, 1.0
    t = np.arange(int(300.0 / dt)) * dt
    phase = (t / period) % 1.0
    z = SIGMA * 10 * (1.0 - np.abs(2.0 * phase - 1.0))
    x = np.column_stack([np.full_like(t, 0.045), np.zeros_like(t), z])
    f = pept.analyse(trajectory(t, x), sigma_units=True, dr=1.0, dz=1.0, z_range=(0.0, 10.0))
    expected = 661 * math.pi * SIGMA ** 3 / 6 / (math.pi * (0.0475 ** 2 - 0.0425 ** 2) * SIGMA) / 10
    eta = f.grid_of("eta")[:, 5]
    worst = float(np.max(np.abs(eta / expected - 1)))
    check(worst < 2 * dt / period and np.all(np.delete(f.grid_of("eta"), 5, axis=1) == 0),
          f"triangle wave: every row's eta {expected:.5g} to {worst:.2g} (bound "
          f"{2 * dt / period:.2g}), other columns 0")


def check_two_tracers(check: Checks, work: str) -> None:
    """Two tracers at rest in two bins, in one file: each holds half the time
    (the tracers are samples of the same bed); emulated, both stay."""
    t = np.arange(0.0, 100.0, 1e-3)
    places = {0: (0.03, 0.0, 0.01), 5: (0.0, 0.06, 0.03)}
    time = np.concatenate([t, t])
    ids = np.repeat(list(places), len(t))
    x = np.concatenate([np.tile(p, (len(t), 1)) for p in places.values()])
    order = np.lexsort((ids, time))
    path = os.path.join(work, "two.txt")
    pept.write_trajectory(trajectory(time[order], x[order], ids[order], interval=1e-3), path)
    two = pept.read_trajectory(path)
    f = pept.analyse(two, sigma_units=True, dr=1.0, dz=1.0, z_range=(0.0, 10.0))
    eta = f.grid_of("eta")
    half = [661 * math.pi * SIGMA ** 3 / 6 * 0.5 / (math.pi * ((R_I + (ir + 1) * SIGMA) ** 2 - (
        R_I + ir * SIGMA) ** 2) * SIGMA) for ir in (2, 8)]
    check(len(two.tracers()) == 2 and math.isclose(eta[2, 2], half[0], rel_tol=1e-9)
          and math.isclose(eta[6, 8], half[1], rel_tol=1e-9)
          and np.count_nonzero(eta) == 2 and f.values["T2_z"][2 * 11 + 2] == 0.0,
          f"two tracers at rest: half the time each, eta {eta[2, 2]:.6g} and {eta[6, 8]:.6g} "
          "(exact), T2 0")
    events = pept.emulate(two, 1.5e-3, random=True, seed=2)
    pept.write_trajectory(events, os.path.join(work, "two-events.txt"))
    back = pept.read_trajectory(os.path.join(work, "two-events.txt"))
    check([k for k, _ in back.tracers()] == [0, 5], "emulated, both tracers, in time order")


# --------------------------------------------------------------------------
# 4. Bad input
# --------------------------------------------------------------------------

HEADER = ["# annulus tracer trajectory 1", "# source: test", "# units: time s, length m",
          "# frame: lab Cartesian; annulus axis x0 0 y0 0; base mean height 0; R_i 0.0175 "
          "R_o 0.0725", "# grains: count 661 diameter 0.005", "# tracers: 1 interval 0.001",
          "# columns: time id x y z"]
ROWS = ["0.001 0 0.03 0 0.01", "0.002 0 0.0301 0 0.0101", "0.003 0 0.0302 0 0.0102"]


def bad_files() -> list[tuple[str, list[str], int, str]]:
    """(name, lines, the line named (0: none), what the message says)."""
    h, r = HEADER, ROWS
    return [
        ("non-numeric", h + r[:1] + ["0.002 0 abc 0 0.0101"] + r[2:], 9, "'abc' is not a number"),
        ("not finite", h + r[:2] + ["0.003 0 nan 0 0.0102"], 10, "not a finite number"),
        ("time decreasing", h + r[:2] + ["0.0015 0 0.0302 0 0.0102"], 10, "times must increase"),
        ("time repeated", h + r[:2] + ["0.002 0 0.0302 0 0.0102"], 10, "times must increase"),
        ("too few columns", h + r[:1] + ["0.002 0 0.0301 0"], 9, "4 values, expected 5"),
        ("too many columns", h + ["0.001 0 0.03 0 0.01 7"], 8, "6 values, expected 5"),
        ("header value missing", h[:4] + ["# grains: count 661"] + h[5:] + r, 5,
         "malformed '# grains:' line"),
        ("header value not a number", h[:5] + ["# tracers: 1 interval fast"] + h[6:] + r, 6,
         "'fast' is not a number"),
        ("header line missing", h[:3] + h[4:] + r, 0, "no '# frame:' header line"),
        ("header out of order", h[:2] + [h[3], h[2]] + h[4:] + r, 4, "'units' after 'frame'"),
        ("unknown units", h[:2] + ["# units: time s, length ft"] + h[3:] + r, 3, "unknown units"),
        ("other format", ["# annulus tracer trajectory 2"] + h[1:] + r, 1, "not supported"),
        ("id not a grain", h + ["0.001 0.5 0.03 0 0.01"], 8, "not a grain index"),
        ("two tracers, one declared", h + r[:1] + ["0.001 3 0.03 0 0.01"], 9, "one more tracer"),
        ("no data", h, 0, "no data lines"),
        ("plain: non-numeric", ["# t x y z", "0 1 2 3", "1 1 2 x"], 3, "'x' is not a number"),
        ("plain: times equal", ["0 1 2 3", "1 1 2 3", "1 1 2 4"], 3, "times must increase"),
        ("plain: wrong column count", ["0 1 2 3", "1 1 2 3 4"], 2, "5 values, expected 4"),
        ("empty file", [], 0, "empty file"),
    ]


def check_bad_input(check: Checks, work: str) -> None:
    for name, lines, line, what in bad_files():
        path = os.path.join(work, "bad-" + name.replace(" ", "-").replace(":", "") + ".txt")
        with open(path, "w") as f:
            f.write("\n".join(lines) + ("\n" if lines else ""))
        try:
            pept.read_trajectory(path)
            message = None
        except annulus.InputError as error:
            message = str(error)
        prefix = f"{path}:{line}: " if line else f"{path}: "
        check(message is not None and message.startswith(prefix) and what in message,
              f"bad input, {name}: {message!r}".replace(work + os.sep, ""))
    check(raises(lambda: pept.read_trajectory(os.path.join(work, "absent.txt")), "no such file"),
          "a missing file: InputError")


def raises(action, what: str) -> bool:
    try:
        action()
    except (annulus.InputError, ValueError) as error:
        return what in str(error)
    return False


# --------------------------------------------------------------------------
# 5. The command line
# --------------------------------------------------------------------------

def tool(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


def check_command_line(check: Checks, work: str, billiard_path: str, exact: str) -> None:
    out = os.path.join(work, "cli")
    events = os.path.join(out, "events.txt")
    p = tool("emulate", billiard_path, "-o", events, "--interval", "0.0015", "--random",
             "--error", "0.002", "--seed", "3")
    check(p.returncode == 0 and os.path.exists(events), f"emulate: exit {p.returncode}")
    fields = os.path.join(out, "fields.txt")
    p = tool("analyse", events, "-o", fields, "--like", exact, "--blocks", "20")
    check(p.returncode == 0, f"analyse: exit {p.returncode}: {p.stdout.splitlines()[:1]}")
    ds = annulus.read_fields(fields)
    compared, _, n = crosscheck.field_comparisons(ds, annulus.read_fields(exact), np)
    check(n > 0 and len(compared) == 10, f"field_comparisons against the exact set: {n} bins, "
          + ", ".join(f"{c['name']} chi2 {c['chi2']:.3g}" for c in compared[:4]))
    status = plot.main([fields, "--out", os.path.join(out, "plots"), "--only", "eta-z,band,flow"])
    check(status == 0, "annulus-plot draws the PEPT set")
    plain = os.path.join(out, "plain.txt")
    t, x = billiard(30.0, 2e-3, 2 * G * SIGMA, 20.0, 2)
    np.savetxt(plain, np.column_stack([t * 1e3, x * 1e3]), fmt="%.6f", header="t/ms x y z/mm")
    p = tool("analyse", plain, "-o", os.path.join(out, "plain", "fields.txt"), "--units",
             "mm,ms", "--radii", "17.5", "72.5", "--grains", "661", "--diameter", "5",
             "--sigma", "--dr", "1", "--dz", "1", "--z-range", "0", "10")
    check(p.returncode == 0 and annulus.read_fields(os.path.join(out, "plain", "fields.txt"))
          .nr == 11, f"a plain mm,ms file with --radii --grains --diameter: exit {p.returncode}")
    check_tool_errors(check, work, billiard_path, exact)


def check_tool_errors(check: Checks, work: str, billiard_path: str, exact: str) -> None:
    target = os.path.join(work, "cli-bad", "fields.txt")
    bad = os.path.join(work, "bad-non-numeric.txt")
    cases = [
        (("analyse", billiard_path, "-o", target, "--lags", "0"), 2, "lags"),
        (("analyse", billiard_path, "-o", target, "--dr", "0.003"), 2, "does not divide"),
        (("analyse", billiard_path, "-o", target, "--error", "big"), 2, "is not 'fit'"),
        (("emulate", billiard_path, "-o", target, "--interval", "-1"), 2, "--interval"),
        (("emulate", billiard_path, "-o", target, "--error", "fit"), 2, "not 'fit'"),
        (("analyse", billiard_path, "-o", target, "--like", exact, "--box"), 2, "either like"),
        (("analyse", billiard_path, "-o", target, "--like", exact, "--dz", "1"), 2,
         "either like"),
        (("analyse", billiard_path), 2, "-o"),
        (("analyse", bad, "-o", target), 1, f"{bad}:9: 'abc' is not a number"),
        (("emulate", bad, "-o", target), 1, f"{bad}:9:"),
        (("analyse", billiard_path, "-o", target, "--like", bad), 1, "not a USER-ANNULUS"),
    ]
    for args, status, what in cases:
        p = tool(*args)
        check(p.returncode == status and "annulus-pept: error: " in p.stderr and what in p.stderr
              and not os.path.exists(os.path.dirname(target)),
              f"{' '.join(a.replace(work + os.sep, '') for a in args[:1] + args[2:])}: exit "
              f"{p.returncode} (expected {status}), nothing written: "
              + p.stderr.strip().splitlines()[-1].replace(work + os.sep, ""))


def main() -> int:
    work = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp(prefix="test_pept.")
    os.makedirs(work, exist_ok=True)
    check = Checks()
    print("# 1. the emulator")
    check_emulator(check, work)
    print("# 2. straight flights")
    check_flights(check)
    print("# 3. the billiard and the triangle wave")
    billiard_path, exact = check_billiard(check, work)
    check_triangle(check)
    check_two_tracers(check, work)
    print("# 4. bad input")
    check_bad_input(check, work)
    print("# 5. the command line")
    check_command_line(check, work, billiard_path, exact)
    if check.failures:
        print(f"{len(check.failures)} check(s) failed:")
        for what in check.failures:
            print("  " + what)
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
