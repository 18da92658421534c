#!/usr/bin/env python3
"""The Python package against the Python RQA tools, in one process: the same float32-representable
Rössler series, the same settings (m = 3, tau = 6, eps = 1.2, Euclidean, l_min = v_min = 2), each
tool's profile, one run each, wall seconds of the call from Python (array in, measures out).

Run from the repository root (installs the tools and the package's wheel into a throwaway
virtualenv; the wheel is built with `maturin build --release`):

    python3 benches/compare/compare_python.py              # N = 2000 check, timings at 10^4 and 5·10^4
    python3 benches/compare/compare_python.py --sizes 20000
    python3 benches/compare/compare_python.py --sizes 50238 --skip-pyrqa   # PyRQA takes minutes there

Exits non-zero if a profile disagrees with its tool beyond compare_rqa.py's tolerances.
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile
import time
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
VENV = os.path.join(tempfile.gettempdir(), "roadchaos-python-compare-venv")
TOOLS = ["numpy", "maturin==1.16.0", "accrqa==1.0.3", "pyunicorn==1.0.0", "pyrqa==8.1.0", "pyopencl",
         "pocl-binary-distribution"]


def ensure_venv():
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.executable) == os.path.realpath(py):
        return
    if not os.path.exists(py):
        venv.create(VENV, with_pip=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *TOOLS], check=True)
    env = dict(os.environ, CARGO_TARGET_DIR=os.path.join(ROOT, "target", "py"))
    wheels = os.path.join(ROOT, "target", "wheels")
    subprocess.run([os.path.join(VENV, "bin", "maturin"), "build", "-q", "--release", "--out", wheels],
                   cwd=os.path.join(ROOT, "crates", "py"), env=env, check=True)
    wheel = max(glob.glob(os.path.join(wheels, "roadchaos-*.whl")), key=os.path.getmtime)
    subprocess.run([py, "-m", "pip", "install", "-q", "--force-reinstall", "--no-deps", wheel], check=True)
    os.execv(py, [py, *sys.argv])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="*", default=[10_000, 50_000])
    ap.add_argument("--skip-pyrqa", action="store_true", help="time roadchaos, AccRQA and pyunicorn only")
    args = ap.parse_args()
    ensure_venv()
    sys.path.insert(0, HERE)
    import numpy as np
    import roadchaos as rc
    from compare_rqa import accrqa_measures, compare, pyrqa_measures, pyunicorn_measures, rossler_x

    m, tau, eps = 3, 6, 1.2

    def ours(x, profile):
        t = time.perf_counter()
        r = rc.rqa(x, dim=m, delay=tau, eps=eps, profile=profile)
        return r, time.perf_counter() - t

    tools = [("AccRQA", "accrqa", accrqa_measures, 1e-9), ("pyunicorn", "pyunicorn", pyunicorn_measures, 1e-9),
             ("PyRQA", "pyrqa", pyrqa_measures, 1e-6)]
    x = rossler_x(2000 + (m - 1) * tau)
    ok_all = True
    print("## Agreement from Python (N = 2000 embedded points)\n")
    print("| tool (profile) | measures | largest relative difference |")
    print("| --- | --- | --- |")
    for tool, profile, fn, tol in tools:
        theirs, _ = fn(x, m, tau, eps)
        mine, _ = ours(x, profile)
        ok, worst, _ = compare(tool, theirs, mine, tol)
        ok_all &= ok
        print(f"| {tool} ({profile}) | {len(theirs)} | {worst:.1e} |")
    print("\n## Times (wall seconds of one call each, same process, same data)\n")
    print(f"roadchaos {rc.__version__} on {os.cpu_count()} cores (all measures); the peers' calls as in compare_rqa.py\n")
    print("| N | roadchaos.rqa | AccRQA cpu (DET + LAM) | PyRQA (PoCL, CPU) | pyunicorn | AccRQA / roadchaos |")
    print("| --- | --- | --- | --- | --- | --- |")
    for n in args.sizes:
        x = rossler_x(n + (m - 1) * tau)
        _, t_ours = ours(x, "accrqa")
        _, t_acc = accrqa_measures(x, m, tau, eps)
        t_pyrqa = "skipped"
        if not args.skip_pyrqa:
            t_pyrqa = f"{pyrqa_measures(x, m, tau, eps)[1]:.2f}"
        t_py = "skipped (N×N float32 matrix)"
        if n <= 10_000:
            _, t = pyunicorn_measures(x, m, tau, eps)
            t_py = f"{t:.2f}"
        print(f"| {n} | {t_ours:.3f} | {t_acc:.2f} | {t_pyrqa} | {t_py} | {t_acc / t_ours:.1f} |")
    print("\nall profiles agree with their tools" if ok_all else "\nMISMATCH")
    sys.exit(0 if ok_all else 1)


if __name__ == "__main__":
    main()
