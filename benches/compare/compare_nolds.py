#!/usr/bin/env python3
"""Reproducible comparison of `roadchaos invariants` with nolds (`lyap_r`, `corr_dim`): the largest
Lyapunov exponent and the correlation dimension of series whose values are known, clean and with
5 % observational noise, the accuracy and the times side by side.

Run from the repository root (installs nolds into a throwaway virtualenv unless it is importable):

    python3 benches/compare/compare_nolds.py            # the table of docs/benchmarks.md
    python3 benches/compare/compare_nolds.py --quick    # Hénon only

nolds runs with the same embedding and, for `lyap_r`, once with the same Theiler window and
horizon as roadchaos (its divergence curve is then roadchaos' to 1e-12: crates/py/tests) and once
with its own defaults (the mean period from the FFT, 20 steps); its line is fitted by least
squares over the whole curve (`fit="poly"`: RANSAC needs scikit-learn). `corr_dim` runs with its
default radii (0.1 to 0.5 standard deviations). nolds holds the N x N distance matrix, so every
series is N = 5000 points; roadchaos' Lorenz row at N = 20 000 is the one its tests check.
"""
import argparse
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
VENV = os.path.join(tempfile.gettempdir(), "roadchaos-nolds-compare-venv")
TOOLS = ["numpy", "nolds==0.6.2"]


def ensure_tools():
    try:
        import nolds  # noqa: F401
        import numpy  # noqa: F401
        return
    except ImportError:
        pass
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.executable) == os.path.realpath(py):
        raise SystemExit("nolds did not install into " + VENV)
    if not os.path.exists(py):
        venv.create(VENV, with_pip=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *TOOLS], check=True)
    os.execv(py, [py, *sys.argv])


def build():
    """The release binary, built once before anything is timed."""
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "roadchaos-cli"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "roadchaos")


def henon(n):
    x, y, out = 0.1, 0.0, []
    for i in range(n + 1000):
        x, y = 1.0 - 1.4 * x * x + y, 0.3 * x
        if i >= 1000:
            out.append(x)
    return out


def logistic(n):
    x, out = 0.1234, []
    for i in range(n + 100):
        x = 4.0 * x * (1.0 - x)
        if i >= 100:
            out.append(x)
    return out


def lorenz(n, dt):
    """x of Lorenz (sigma 10, rho 28, beta 8/3), RK4 at h = 0.005, every dt after 1000 samples."""
    def f(s):
        x, y, z = s
        return (10.0 * (y - x), x * (28.0 - z) - y, x * y - 8.0 / 3.0 * z)

    h, s, out = 0.005, (1.0, 1.0, 20.0), []
    per = round(dt / h)
    for i in range((n + 1000) * per):
        k1 = f(s)
        k2 = f(tuple(a + 0.5 * h * b for a, b in zip(s, k1)))
        k3 = f(tuple(a + 0.5 * h * b for a, b in zip(s, k2)))
        k4 = f(tuple(a + h * b for a, b in zip(s, k3)))
        s = tuple(a + h / 6 * (p + 2 * q + 2 * r + w) for a, p, q, r, w in zip(s, k1, k2, k3, k4))
        if i % per == per - 1 and i // per >= 1000:
            out.append(s[0])
    return out


def noisy(x, level, seed=1):
    import numpy as np
    x = np.asarray(x)
    return (x + level * x.std() * np.random.default_rng(seed).standard_normal(len(x))).tolist()


def ours(binary, x, m, tau, dt, tmp):
    path = os.path.join(tmp, "x.csv")
    with open(path, "w") as f:
        f.write("x\n" + "\n".join(repr(v) for v in x) + "\n")
    cmd = [binary, "invariants", path, "--column", "1", "--dim", str(m), "--delay", str(tau),
           "--dt", repr(dt), "--dims", str(m)]
    t = time.perf_counter()
    out = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    return out, time.perf_counter() - t


def theirs(x, m, tau, dt, theiler, horizon):
    import nolds
    import numpy as np
    x = np.asarray(x)
    t = time.perf_counter()
    same = nolds.lyap_r(x, emb_dim=m, lag=tau, min_tsep=theiler - 1, trajectory_len=horizon + 1,
                        fit="poly") / dt
    t_same = time.perf_counter() - t
    t = time.perf_counter()
    own = nolds.lyap_r(x, emb_dim=m, lag=tau, fit="poly") / dt
    t_own = time.perf_counter() - t
    t = time.perf_counter()
    d2 = nolds.corr_dim(x, m, lag=tau, fit="poly")
    t_d2 = time.perf_counter() - t
    return same, own, d2, t_same, t_own, t_d2


def cell(v, want):
    if v is None or not math.isfinite(v):
        return "none"
    return f"{v:.3f} ({100 * (v - want) / want:+.1f} %)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    ensure_tools()
    binary = build()
    n = 5000
    cases = [("Hénon x", henon(n), 2, 1, 1.0, 0.419, 1.22)]
    if not args.quick:
        cases += [("logistic r = 4", logistic(n), 1, 1, 1.0, math.log(2), None),
                  ("Lorenz x", lorenz(n, 0.04), 3, 3, 0.04, 0.906, 2.05)]
    print("| series | noise | lambda_1 | roadchaos Rosenstein | roadchaos Kantz | nolds lyap_r, same settings"
          " | nolds lyap_r, its defaults | D2 | roadchaos D2 | nolds corr_dim | roadchaos s | nolds s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        rows = [(name, level, x if level == 0 else noisy(x, level), m, tau, dt, lam, d2)
                for name, x, m, tau, dt, lam, d2 in cases for level in (0.0, 0.05)]
        if not args.quick:
            rows.append(("Lorenz x, N = 20 000, dt 0.01", 0.0, lorenz(20000, 0.01), 3, 10, 0.01, 0.906, 2.05))
        for name, level, x, m, tau, dt, lam, d2 in rows:
            r, t_ours = ours(binary, x, m, tau, dt, tmp)
            dims = r["correlation"]["dimensions"][0]["D2"]
            if len(x) > n:
                same = own = their_d2 = None
                t_theirs = "(N x N matrix: 3.2 GB)"
            else:
                same, own, their_d2, t1, t2, t3 = theirs(x, m, tau, dt, r["theiler"], r["horizon"])
                t_theirs = f"{t1:.2f} + {t2:.2f} + {t3:.2f}"
            print(f"| {name} | {100 * level:.0f} % | {lam:.3f} | {cell(r['rosenstein']['exponent'], lam)}"
                  f" | {cell(r['kantz']['exponent'], lam)} | {cell(same, lam)} | {cell(own, lam)}"
                  f" | {d2 if d2 else '—'} | {cell(dims, d2) if d2 else f'{dims:.3f}'}"
                  f" | {cell(their_d2, d2) if d2 else (f'{their_d2:.3f}' if their_d2 else 'none')}"
                  f" | {t_ours:.2f} | {t_theirs} |")


if __name__ == "__main__":
    main()
