#!/usr/bin/env python3
"""Reproducible check of `roadchaos basin --attractors` against an independent integration
(SciPy's solve_ivp, DOP853 at rtol 1e-11) and against pynamicalsys (its basin_of_attraction on
the stroboscopic map and its basin_entropy), with times side by side.

Two systems (`--system`):

- `twin-well` (default): Duffing's twin well x'' + 0.25 x' - x + x^3 = 0.12 sin(1.2 t), both
  wells kept (no escape short of |x| = 10), on a grid of (x, v) in [-1.8, 1.8] x [-1.2, 1.2]:
  two period-1 attractors, one in each well; also timed against pynamicalsys.
- `quarter-car`: the paper's Eq. 8 as printed at point '1' (omega = 1.5, a = 0.08; C1 = 0.001,
  C2 = 0.5, A2 = 1, A3 = -16, M = 5), the grid (y, v) across the unforced well with x2 on the
  steady state of Eq. 9 (computed here from its closed form), escape at |y| = 0.5.

Run from the repository root (installs the tools into a throwaway virtualenv unless importable):

    python3 benches/compare/compare_attractors.py            # 200 x 200: agreement, S_b, times
    python3 benches/compare/compare_attractors.py --quick    # 60 x 60, 200 cells sampled
    python3 benches/compare/compare_attractors.py --side 1000   # times at 1000 x 1000 too
    python3 benches/compare/compare_attractors.py --system quarter-car   # 100 x 100, 200 cells
    python3 benches/compare/compare_attractors.py --a 0.25 --check-runs 8 --no-timing
        # a fractal boundary: step-sensitive cells marked by eight runs at finer steps

Exits non-zero if fewer than 99.5 % of the sampled cells that are not step-sensitive get the
same attractor from SciPy, if a fraction is off by more than three standard errors, or if S_b or
S_bb differs from pynamicalsys's beyond 1e-12.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
VENV = os.path.join(tempfile.gettempdir(), "roadchaos-attractors-compare-venv")
TOOLS = ["numpy", "scipy", "pynamicalsys==1.7.0"]
DELTA, BOUND = 0.25, 10.0
TWIN_FILE = os.path.join(ROOT, "models", "duffing-two-wells.toml")
# the quarter car of Eq. 8 as printed (the paper's parameters)
C1, C2, A2, A3, M = 0.001, 0.5, 1.0, -16.0, 5.0
SADDLE = 1 / math.sqrt(-A3)
BARRIER_SPEED = math.sqrt(2 * (SADDLE ** 2 / 2 + A3 * SADDLE ** 4 / 4))


def twin_rhs(omega, a):
    def rhs(t, s):
        return [s[1], -DELTA * s[1] + s[0] - s[0] ** 3 + a * math.sin(omega * t)]
    return rhs


def car_rhs(omega, a):
    def rhs(t, s):
        y, v, x2, w = s
        spring = y + A3 * y ** 3
        x0, dx0 = a * math.cos(omega * t), -a * omega * math.sin(omega * t)
        x2dd = -C2 * w - A2 * M * x2 + M * (C1 * v + spring) + M * (A2 * x0 + C2 * dx0)
        return [v, -C1 * v - spring - x2dd, w, x2dd]
    return rhs


def car_initial(omega, a, y, v):
    """x2 on the steady state of Eq. 9 with the suspension frozen: x2'' + C2 x2' + A2 M x2 =
    M a (A2 cos wt - C2 w sin wt), so x2 = A cos(wt + phi - psi) at t = 0."""
    detune = A2 * M - omega ** 2
    gain = M * math.hypot(A2, C2 * omega) / math.hypot(detune, C2 * omega)
    phase = math.atan2(C2 * omega, A2) - math.atan2(C2 * omega, detune)
    return [y, v, gain * a * math.cos(phase), -gain * a * omega * math.sin(phase)]


SYSTEMS = {
    "twin-well": dict(model=TWIN_FILE, omega=1.2, a=0.12, x=(-1.8, 1.8), v=(-1.2, 1.2), side=200,
                      rhs=twin_rhs, margin=lambda s: abs(s[0]) - BOUND,
                      initial=lambda omega, a, x, v: [x, v]),
    "quarter-car": dict(model="quarter-car", omega=1.5, a=0.08, x=(-SADDLE, SADDLE),
                        v=(-BARRIER_SPEED, BARRIER_SPEED), side=100, rhs=car_rhs,
                        margin=lambda s: abs(s[0]) - 2 * SADDLE, initial=car_initial),
}


def ensure_tools():
    try:
        import numpy  # noqa: F401
        import scipy  # noqa: F401
        import pynamicalsys  # noqa: F401
        return
    except ImportError:
        pass
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.executable) == os.path.realpath(py):
        raise SystemExit("the tools did not install into " + VENV)
    if not os.path.exists(py):
        venv.create(VENV, with_pip=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *TOOLS], check=True)
    os.execv(py, [py, *sys.argv])


def build():
    """The release binary, built once before anything is timed."""
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "roadchaos-cli"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "roadchaos")


def axis(lo, hi, n):
    """The CLI's axis: from + k/(n-1) (to - from)."""
    return [lo + (k / (n - 1)) * (hi - lo) for k in range(n)]


def ours(binary, tmp, system, side, check_step, runs=1):
    sy = SYSTEMS[system]
    labels, table = os.path.join(tmp, "labels.csv"), os.path.join(tmp, "att.csv")
    cmd = [binary, "basin", "--model", sy["model"], "--omega", str(sy["omega"]), "--a", str(sy["a"]),
           "--y0", f"{sy['x'][0]!r}:{sy['x'][1]!r}:{side}", "--v0", f"{sy['v'][0]!r}:{sy['v'][1]!r}:{side}",
           "--attractors", table, "--out", labels]
    if check_step:
        cmd += ["--check-step", "--check-runs", str(runs)]
    t = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    seconds = time.perf_counter() - t
    with open(labels) as f:
        cells = list(csv.DictReader(f))
    with open(table) as f:
        attractors = list(csv.DictReader(f))
    return json.loads(out), cells, attractors, seconds


def scipy_end(system, state, periods):
    """The strobe point after `periods` forcing periods by DOP853, or None if it escaped."""
    from scipy.integrate import solve_ivp
    sy = SYSTEMS[system]

    def out(t, s):
        return sy["margin"](s)
    out.terminal = True
    r = solve_ivp(sy["rhs"](sy["omega"], sy["a"]), (0.0, periods * 2 * math.pi / sy["omega"]), state,
                  method="DOP853", rtol=1e-11, atol=1e-12, events=out)
    return None if r.status == 1 else r.y[:, -1]


def agreement(system, cells, attractors, side, sample, seed):
    """Sampled cells integrated by SciPy for the periods the cell took plus 40, their end assigned
    to the nearest attractor point within 1e-4 (max norm over every component)."""
    import numpy as np
    sy = SYSTEMS[system]
    rng = np.random.default_rng(seed)
    xs, vs = axis(*sy["x"], side), axis(*sy["v"], side)
    columns = list(attractors[0].keys()) if attractors else []
    components = columns[columns.index("point") + 1:] if columns else []
    points = [(a["attractor"], [float(a[c]) for c in components]) for a in attractors]
    picked = rng.choice(len(cells), size=min(sample, len(cells)), replace=False)
    same = same_ns = ns = 0
    counts = {}
    for k in picked:
        c = cells[k]
        periods = int(c["settled_after [forcing periods]"]) + 40
        start = sy["initial"](sy["omega"], sy["a"], xs[k // side], vs[k % side])
        end = scipy_end(system, start, periods)
        if end is None:
            theirs = "escaped"
        else:
            d, name = min((max(abs(e - x) for e, x in zip(end, p)), n) for n, p in points)
            theirs = name if d < 1e-4 else "none"
        counts[theirs] = counts.get(theirs, 0) + 1
        hit = theirs == c["label"]
        same += hit
        if c["step_sensitive"] != "true":
            ns += 1
            same_ns += hit
    return {"sampled": len(picked), "same": same, "not_sensitive": ns, "same_not_sensitive": same_ns,
            "scipy_counts": counts}


def pynamicalsys_run(side, periods, intersections):
    """pynamicalsys's basin_of_attraction on the same grid: RK4 at the CLI's step, `periods`
    forcing periods of transient, then `intersections` strobe points, clustered by DBSCAN."""
    import numpy as np
    from numba import njit
    from pynamicalsys import ContinuousDynamicalSystem

    @njit
    def twin(t, u, p):
        return np.array([u[1], -p[0] * u[1] + u[0] - u[0] ** 3 + p[1] * np.sin(p[2] * t)])

    sy = SYSTEMS["twin-well"]
    omega, amp = sy["omega"], sy["a"]
    ds = ContinuousDynamicalSystem(equations_of_motion=twin, system_dimension=2, number_of_parameters=3)
    period = 2 * math.pi / omega
    steps = math.ceil(period / 0.025)
    ds.integrator("rk4", time_step=period / steps)
    xs, vs = axis(*sy["x"], side), axis(*sy["v"], side)
    u = np.array([[x, v] for x in xs for v in vs])
    args = dict(num_intersections=intersections, parameters=[DELTA, amp, omega],
                transient_time=periods * period, map_type="SM", sampling_time=period, eps=0.05)
    ds.basin_of_attraction(u[:16], **args)  # compiled before the clock starts
    t = time.perf_counter()
    labels = ds.basin_of_attraction(u, **args)
    return labels, time.perf_counter() - t


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="60 x 60 and 200 sampled cells")
    p.add_argument("--side", type=int, default=None, help="also time both at this grid side")
    p.add_argument("--sample", type=int, default=400, help="cells integrated by SciPy")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--system", choices=sorted(SYSTEMS), default="twin-well")
    p.add_argument("--a", type=float, default=None, help="the forcing amplitude (the system's by default)")
    p.add_argument("--check-runs", type=int, default=1,
                   help="runs at finer steps that mark step-sensitive cells (roadchaos basin --check-runs)")
    p.add_argument("--no-timing", action="store_true", help="skip the timing against pynamicalsys")
    a = p.parse_args()
    if a.a is not None:
        SYSTEMS[a.system]["a"] = a.a
    ensure_tools()
    import numpy as np
    from pynamicalsys.common.basin_analysis import basin_entropy as pyn_entropy
    binary = build()
    system = a.system
    side = 60 if a.quick else SYSTEMS[system]["side"]
    sample = 200 if a.quick or system == "quarter-car" else a.sample
    failed = []
    with tempfile.TemporaryDirectory() as tmp:
        measures, cells, attractors, _ = ours(binary, tmp, system, side, check_step=True, runs=a.check_runs)
        sensitive = measures["step_sensitive"]["share"]
        agree = agreement(system, cells, attractors, side, sample, a.seed)
        share = agree["same_not_sensitive"] / max(agree["not_sensitive"], 1)
        print(f"{system}, {side} x {side}: {len(attractors)} attractor points, step-sensitive share {sensitive:.4f}")
        print(f"SciPy DOP853 (rtol 1e-11) on {agree['sampled']} sampled cells: {agree['same']} same labels; "
              f"{agree['same_not_sensitive']} of {agree['not_sensitive']} not step-sensitive ({100 * share:.2f} %); "
              f"SciPy's counts {agree['scipy_counts']}")
        if share < 0.995:
            failed.append(f"agreement {share:.4f} < 0.995")
        n = agree["sampled"]
        for name, f in measures["fractions"].items():
            got = agree["scipy_counts"].get(name, 0) / n
            se = math.sqrt(max(f["fraction"] * (1 - f["fraction"]), 1e-12) / n)
            ok = abs(got - f["fraction"]) <= 3 * se
            print(f"  {name}: grid {f['fraction']:.4f} +- {f['standard_error']:.4f}, SciPy sample {got:.4f} "
                  f"(3 standard errors of the sample: {3 * se:.4f}) {'ok' if ok else 'OFF'}")
            if not ok:
                failed.append(f"fraction of {name}")
        codes = np.array([int(c["label_code"]) for c in cells]).reshape(side, side)
        sb, sbb = pyn_entropy(codes, 5)
        ent = measures["basin_entropy"]
        print(f"S_b {ent['S_b']:.12f} (pynamicalsys {sb:.12f}), S_bb {ent['S_bb']:.12f} (pynamicalsys {sbb:.12f})")
        if abs(sb - ent["S_b"]) > 1e-12 or abs(sbb - ent["S_bb"]) > 1e-12:
            failed.append("basin entropy differs from pynamicalsys's")
        timed = system == "twin-well" and not a.no_timing
        sides = sorted({side} | ({a.side} if a.side else set())) if timed else []
        for s in sides:
            m, cells_s, _, ours_s = ours(binary, tmp, system, s, check_step=False)
            periods = max(int(c["settled_after [forcing periods]"]) for c in cells_s)
            theirs, theirs_s = pynamicalsys_run(s, periods, 8)
            ours_codes = np.array([int(c["label_code"]) for c in cells_s])
            # the same partition up to the labels' names
            pairs = {}
            for o, t in zip(ours_codes, theirs):
                pairs[(o, t)] = pairs.get((o, t), 0) + 1
            best = {}
            for (o, t), k in pairs.items():
                if k > best.get(t, (0, None))[0]:
                    best[t] = (k, o)
            matched = sum(k for k, _ in best.values())
            print(f"{s} x {s}: roadchaos {ours_s:.2f} s (early stopping, at most {periods} periods), "
                  f"pynamicalsys {theirs_s:.2f} s (RK4 at the same step, {periods} periods then 8 strobe points, DBSCAN): "
                  f"{theirs_s / ours_s:.1f}x; the same partition on {100 * matched / len(theirs):.2f} % of cells")
    if failed:
        print("FAILED: " + "; ".join(failed))
        sys.exit(1)


if __name__ == "__main__":
    main()
