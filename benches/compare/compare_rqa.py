#!/usr/bin/env python3
"""Reproducible comparison of roadchaos-rqa with AccRQA, pyunicorn and PyRQA: the same data and settings,
values and times side by side, and a check that each of our profiles equals its tool's numbers.

Run from the repository root (installs the tools into a throwaway virtualenv):

    python3 benches/compare/compare_rqa.py            # N = 2000 check, timings at N = 10^4 and 5·10^4
    python3 benches/compare/compare_rqa.py --quick    # check only
    python3 benches/compare/compare_rqa.py --speedup 50238 --repeats 3
                                                      # roadchaos against AccRQA only, alternately

Exits non-zero if a profile disagrees with its tool beyond the tolerance (1e-9 relative).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import venv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VENV = os.path.join(tempfile.gettempdir(), "roadchaos-rqa-compare-venv")
TOOLS = ["numpy", "accrqa==1.0.3", "pyunicorn==1.0.0", "pyrqa==8.1.0", "pyopencl", "pocl-binary-distribution"]


def ensure_venv():
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.executable) == os.path.realpath(py):
        return
    if not os.path.exists(py):
        venv.create(VENV, with_pip=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *TOOLS], check=True)
    if True:
        os.execv(py, [py, *sys.argv])


def rossler_x(n, dt=0.05, sub=10, transient=100.0):
    import numpy as np
    a, b, c = 0.25, 0.25, 4.0

    def f(s):
        x, y, z = s
        return np.array([-y - z, x + a * y, b + z * (x - c)])

    s = np.array([1.0, 1.0, 0.0])
    h = dt / sub
    out = []
    steps = int(round(transient / dt)) + n
    for k in range(steps):
        for _ in range(sub):
            k1 = f(s); k2 = f(s + 0.5 * h * k1); k3 = f(s + 0.5 * h * k2); k4 = f(s + h * k3)
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if k >= steps - n:
            out.append(s[0])
    # float32-representable values: pyunicorn computes in float32, so every tool sees the same data
    return np.asarray(out, dtype=np.float32).astype(np.float64)


BINARY = os.path.join(ROOT, "target", "release", "roadchaos")


def build_ours():
    """The release CLI, built once: the timings then include the process start but not cargo's."""
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "roadchaos-cli"], cwd=ROOT, check=True)


def ours(path, m, tau, eps, profile, n_rows):
    cmd = [BINARY, "rqa", path,
           "--column", "1", "--dim", str(m), "--delay", str(tau), "--eps", repr(eps),
           "--profile", profile, "--format", "json", "--max-memory", "100000"]
    t = time.perf_counter()
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["measures"], time.perf_counter() - t


def accrqa_measures(x, m, tau, eps):
    import numpy as np
    from accrqa import DET, LAM, RR, accrqaCompPlatform, accrqaDistance
    d, p = accrqaDistance("euclidean"), accrqaCompPlatform("cpu")
    t = time.perf_counter()
    det = DET(x, tau, m, 2, np.array([eps]), d, calculate_ENTR=True, comp_platform=p, tidy_data=False).ravel()
    lam = LAM(x, tau, m, 2, np.array([eps]), d, calculate_ENTR=True, comp_platform=p, tidy_data=False).ravel()
    secs = time.perf_counter() - t
    return {"RR": det[4], "DET": det[0], "L": det[1], "Lmax": det[2], "ENTR": det[3],
            "LAM": lam[0], "TT": lam[1], "Vmax": lam[2], "VENTR": lam[3]}, secs


def pyunicorn_measures(x, m, tau, eps):
    from pyunicorn.timeseries import RecurrencePlot
    t = time.perf_counter()
    rp = RecurrencePlot(x, dim=m, tau=tau, metric="euclidean", threshold=eps, silence_level=3)
    res = {"RR": rp.recurrence_rate(), "DET": rp.determinism(2), "L": rp.average_diaglength(2),
           "Lmax": rp.max_diaglength(), "ENTR": rp.diag_entropy(2), "LAM": rp.laminarity(2),
           "TT": rp.trapping_time(2), "Vmax": rp.max_vertlength(), "VENTR": rp.vert_entropy(2),
           "MRT": rp.mean_recurrence_time(1), "RTE": rp.white_vert_entropy(1)}
    return res, time.perf_counter() - t


def pyrqa_measures(x, m, tau, eps):
    """PyRQA (OpenCL through PoCL on the CPU), Theiler window 1; it computes in float32."""
    from pyrqa.analysis_type import Classic
    from pyrqa.computation import RQAComputation
    from pyrqa.metric import EuclideanMetric
    from pyrqa.neighbourhood import FixedRadius
    from pyrqa.settings import Settings
    from pyrqa.time_series import TimeSeries
    t = time.perf_counter()
    s = Settings(TimeSeries(x, embedding_dimension=m, time_delay=tau), analysis_type=Classic,
                 neighbourhood=FixedRadius(eps), similarity_measure=EuclideanMetric, theiler_corrector=1)
    r = RQAComputation.create(s, verbose=False).run()
    r.min_diagonal_line_length = 2
    r.min_vertical_line_length = 2
    r.min_white_vertical_line_length = 1
    res = {"RR": float(r.recurrence_rate), "DET": r.determinism, "L": r.average_diagonal_line,
           "Lmax": float(r.longest_diagonal_line), "ENTR": r.entropy_diagonal_lines,
           "LAM": r.laminarity, "TT": r.trapping_time, "Vmax": float(r.longest_vertical_line),
           "VENTR": r.entropy_vertical_lines, "MRT": r.average_white_vertical_line,
           "Wmax": float(r.longest_white_vertical_line), "RTE": r.entropy_white_vertical_lines}
    return res, time.perf_counter() - t


def compare(name, theirs, mine, tol):
    worst = 0.0
    rows = []
    for k, v in theirs.items():
        o = mine[k]
        rel = abs(o - v) / max(abs(v), 1e-300) if v != 0 else abs(o)
        worst = max(worst, rel)
        rows.append(f"| {name} | {k} | {v:.12g} | {o:.12g} | {rel:.1e} |")
    return worst <= tol, worst, rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--speedup", type=int, metavar="N",
                    help="only time roadchaos (CLI, process start included) against AccRQA's CPU "
                         "build at N embedded points, alternately, and print the ratios")
    ap.add_argument("--repeats", type=int, default=3, help="pairs of runs for --speedup")
    args = ap.parse_args()
    ensure_venv()
    build_ours()
    import numpy as np
    m, tau, eps = 3, 6, 1.2
    if args.speedup:
        n = args.speedup
        x = rossler_x(n + (m - 1) * tau)
        path = os.path.join(tempfile.mkdtemp(), "x.csv")
        np.savetxt(path, x, fmt="%.17g")
        print(f"| N | run | roadchaos (s) | AccRQA cpu (s) | ratio |\n| --- | --- | --- | --- | --- |")
        for k in range(args.repeats):
            mine, t_ours = ours(path, m, tau, eps, "accrqa", n)
            theirs, t_acc = accrqa_measures(x, m, tau, eps)
            ok, worst, _ = compare("AccRQA", theirs, mine, 1e-9)
            if not ok:
                sys.exit(f"MISMATCH at N = {n}: relative difference {worst:.1e}")
            print(f"| {n} | {k + 1} | {t_ours:.3f} | {t_acc:.2f} | {t_acc / t_ours:.1f} |", flush=True)
        return
    tmp = tempfile.mkdtemp()
    ok_all = True
    print("## Agreement (Rössler x, a = b = 0.25, c = 4, dt = 0.05, m = 3, tau = 6, eps = 1.2, Euclidean, l_min = v_min = 2)\n")
    n = 2000
    x = rossler_x(n + (m - 1) * tau)
    path = os.path.join(tmp, "x.csv")
    np.savetxt(path, x, fmt="%.17g")
    print(f"N = {n} embedded points\n")
    print("| tool (our profile) | measure | tool | roadchaos | relative difference |")
    print("| --- | --- | --- | --- | --- |")
    # PyRQA computes in float32: its RR is a float32 ratio, so it is checked to float32 precision
    for tool, profile, fn, tol in [("AccRQA", "accrqa", accrqa_measures, 1e-9),
                                   ("pyunicorn", "pyunicorn", pyunicorn_measures, 1e-9),
                                   ("PyRQA", "pyrqa", pyrqa_measures, 1e-6)]:
        theirs, _ = fn(x, m, tau, eps)
        mine, _ = ours(path, m, tau, eps, profile, n)
        ok, worst, rows = compare(f"{tool} ({profile})", theirs, mine, tol)
        print("\n".join(rows))
        ok_all &= ok
        # how far the other profiles are from this tool: why profiles matter
        for other in ["accrqa", "pyunicorn", "recurrenceanalysis", "pyrqa"]:
            if other != profile:
                mo, _ = ours(path, m, tau, eps, other, n)
                _, w, _ = compare(tool, {k: theirs[k] for k in ("RR", "DET", "L", "TT")}, mo, 0)
                print(f"| {tool} vs profile {other} | max rel. diff of RR, DET, L, TT | | | {w:.1e} |")
    if not args.quick:
        print("\n## Times (same data, same settings, one run each; wall seconds)\n")
        print("| N | roadchaos (matrix-free, all measures; includes process start) | AccRQA cpu (DET + LAM calls) | PyRQA (PoCL, CPU) | pyunicorn |")
        print("| --- | --- | --- | --- | --- |")
        for n in [10_000, 50_000]:
            x = rossler_x(n + (m - 1) * tau)
            np.savetxt(path, x, fmt="%.17g")
            _, t_ours = ours(path, m, tau, eps, "accrqa", n)
            _, t_acc = accrqa_measures(x, m, tau, eps)
            _, t_pyrqa = pyrqa_measures(x, m, tau, eps)
            t_py = "skipped (N×N float32 distance matrix)"
            if n <= 10_000:
                _, t = pyunicorn_measures(x, m, tau, eps)
                t_py = f"{t:.2f}"
            print(f"| {n} | {t_ours:.2f} | {t_acc:.2f} | {t_pyrqa:.2f} | {t_py} |")
    print("\nall profiles agree with their tools" if ok_all else "\nMISMATCH")
    sys.exit(0 if ok_all else 1)


if __name__ == "__main__":
    main()
