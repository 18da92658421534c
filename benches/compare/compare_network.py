#!/usr/bin/env python3
"""Reproducible comparison of `roadchaos rqa --network` with pyunicorn's RecurrenceNetwork: the same
data and settings, every network measure and every node's degree, local clustering and betweenness,
and the times side by side.

Run from the repository root (installs pyunicorn into a throwaway virtualenv unless it is importable):

    python3 benches/compare/compare_network.py            # agreement at N = 2000, times at N = 2000 and 5000
    python3 benches/compare/compare_network.py --quick    # agreement only

Exits non-zero if a measure disagrees beyond 1e-12 (relative) or a degree differs.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
VENV = os.path.join(tempfile.gettempdir(), "roadchaos-network-compare-venv")
TOOLS = ["numpy", "pyunicorn==1.0.0"]
TOLERANCE = 1e-12
BINARY = None


def ensure_tools():
    try:
        import numpy  # noqa: F401
        import pyunicorn  # noqa: F401
        return
    except ImportError:
        pass
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.executable) == os.path.realpath(py):
        raise SystemExit("pyunicorn did not install into " + VENV)
    if not os.path.exists(py):
        venv.create(VENV, with_pip=True)
    subprocess.run([py, "-m", "pip", "install", "-q", *TOOLS], check=True)
    os.execv(py, [py, *sys.argv])


def build():
    """The release binary, built once before anything is timed."""
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "roadchaos-cli"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "roadchaos")


def ours(path, m, tau, eps, norm, tmp):
    nodes = os.path.join(tmp, "nodes.csv")
    cmd = [BINARY, "rqa", path,
           "--column", "1", "--dim", str(m), "--delay", str(tau), "--eps", repr(eps), "--norm", norm,
           "--profile", "pyunicorn", "--network", "--network-paths", "--network-nodes", nodes]
    t = time.perf_counter()
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    secs = time.perf_counter() - t
    with open(nodes) as f:
        rows = list(csv.DictReader(f))
    per_node = {k: [float(r[k]) for r in rows] for k in ("degree", "local_clustering", "betweenness")}
    return json.loads(out)["network"], per_node, secs


def theirs(x, m, tau, eps, norm):
    from pyunicorn.timeseries import RecurrenceNetwork
    t = time.perf_counter()
    net = RecurrenceNetwork(x, dim=m, tau=tau, metric=norm, threshold=eps, silence_level=3)
    scalars = {"link_density": net.link_density, "transitivity": net.transitivity(),
               "global_clustering": net.global_clustering(), "assortativity": net.assortativity(),
               "average_path_length": net.average_path_length(),
               "transitivity_dimension": net.transitivity_dim_single_scale()}
    per_node = {"degree": net.degree(), "local_clustering": net.local_clustering(),
                "betweenness": net.betweenness()}
    return scalars, per_node, time.perf_counter() - t


def relative(a, b):
    return abs(a - b) / abs(b) if b != 0 else abs(a)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    ensure_tools()
    global BINARY
    BINARY = build()
    import numpy as np
    sys.path.insert(0, HERE)
    from compare_rqa import rossler_x

    m, tau = 3, 6
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "x.csv")
    ok = True
    n = 2000
    x = rossler_x(n + (m - 1) * tau)
    np.savetxt(path, x, fmt="%.17g")
    print(f"## Agreement (Rössler x as in compare_rqa.py, N = {n}, m = {m}, tau = {tau}, profile pyunicorn: d < eps, LOI excluded)\n")
    print("| norm, eps | measure | pyunicorn | roadchaos | relative difference |")
    print("| --- | --- | --- | --- | --- |")
    for norm, pyu_norm, eps in [("euclidean", "euclidean", 1.2), ("maximum", "supremum", 1.0),
                                ("manhattan", "manhattan", 2.0)]:
        mine, my_nodes, _ = ours(path, m, tau, eps, norm, tmp)
        their, their_nodes, _ = theirs(x, m, tau, eps, pyu_norm)
        for k, v in their.items():
            d = relative(mine[k], float(v))
            ok &= d <= TOLERANCE
            print(f"| {norm}, {eps} | {k} | {float(v):.15g} | {mine[k]:.15g} | {d:.1e} |")
        degrees_equal = list(map(int, my_nodes["degree"])) == [int(k) for k in their_nodes["degree"]]
        ok &= degrees_equal
        print(f"| {norm}, {eps} | degree of every node | | | {'equal' if degrees_equal else 'DIFFER'} |")
        for k in ("local_clustering", "betweenness"):
            worst = max(relative(a, float(b)) for a, b in zip(my_nodes[k], their_nodes[k]))
            ok &= worst <= TOLERANCE
            print(f"| {norm}, {eps} | {k} of every node (worst) | | | {worst:.1e} |")
    if not args.quick:
        print("\n## Times (Euclidean, eps = 1.2, all the measures above; one run each, wall seconds)\n")
        print(f"| N | links | roadchaos ({os.cpu_count()} threads; includes process start and the RQA) | pyunicorn (igraph, 1 thread) |")
        print("| --- | --- | --- | --- |")
        for n in [2000, 5000]:
            x = rossler_x(n + (m - 1) * tau)
            np.savetxt(path, x, fmt="%.17g")
            mine, _, t_ours = ours(path, m, tau, 1.2, "euclidean", tmp)
            _, _, t_pyu = theirs(x, m, tau, 1.2, "euclidean")
            print(f"| {n} | {mine['links']} | {t_ours:.2f} | {t_pyu:.2f} |")
    print("\nroadchaos agrees with pyunicorn" if ok else "\nMISMATCH")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
