#!/usr/bin/env python3
"""RQA with thresholds by neighbours: roadchaos' `fan_rqa` and `adaptive_rqa` against pyunicorn's
`RecurrencePlot(..., local_recurrence_rate=f)` and `(..., adaptive_neighborhood_size=k)` on the
same float32-representable input — the
Rössler x-component (crates/py/tests/conftest.py) and the yearly sunspot numbers 1700-2008 of
statsmodels (`statsmodels.datasets.sunspots`, SIDC, public domain) — every measure side by
side with its relative difference and both times.

Run from the repository root with roadchaos, pyunicorn and statsmodels importable (the venv of
scripts/python-setup.sh has all three; the times are those of the build installed, so a
release wheel for the table of docs/benchmarks.md):

    python benches/compare/compare_fan.py           # the table of docs/benchmarks.md
    python benches/compare/compare_fan.py --store   # also rewrite the stored values the tests
                                                    # compare with (crates/py/tests/data/fan_pyunicorn.json)
"""
import argparse
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
STORED = os.path.join(ROOT, "crates", "py", "tests", "data", "fan_pyunicorn.json")
sys.path.insert(0, os.path.join(ROOT, "crates", "py", "tests"))

# (series, m, tau, local recurrence rate)
CASES = [("rossler", 3, 6, 0.05), ("rossler", 2, 3, 0.02), ("sunspots", 3, 2, 0.1),
         ("sunspots", 2, 1, 0.05)]
# (series, m, tau, adaptive neighbourhood size); sunspots with m = 2, tau = 1 has coinciding
# points, whose order numpy's unstable argsort decides in pyunicorn (not compared)
ADAPTIVE = [("rossler", 3, 6, 20), ("rossler", 2, 3, 8), ("sunspots", 3, 2, 10)]
MEASURES = ["RR", "DET", "L", "Lmax", "ENTR", "LAM", "TT", "Vmax", "VENTR"]


def series():
    from conftest import rossler_x
    import statsmodels.api as sm

    sun = sm.datasets.sunspots.load_pandas().data["SUNACTIVITY"].to_numpy()
    # pyunicorn computes in float32: the inputs are float32 values
    return {"rossler": rossler_x(1500).astype(np.float32).astype(float),
            "sunspots": sun.astype(np.float32).astype(float)}


def pyunicorn_measures(x, m, tau, **rule):
    from pyunicorn.timeseries import RecurrencePlot

    rp = RecurrencePlot(x, dim=m, tau=tau, metric="euclidean", normalize=False,
                        silence_level=3, **rule)
    return {"RR": rp.recurrence_rate(), "DET": rp.determinism(2), "L": rp.average_diaglength(2),
            "Lmax": int(rp.max_diaglength()), "ENTR": rp.diag_entropy(2),
            "LAM": rp.laminarity(2), "TT": rp.trapping_time(2), "Vmax": int(rp.max_vertlength()),
            "VENTR": rp.vert_entropy(2)}


def main():
    import roadchaos as rc

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--store", action="store_true", help="rewrite the stored values")
    args = ap.parse_args()
    data = series()
    stored = {"sunspots": data["sunspots"].tolist(), "cases": [], "adaptive": []}
    print("| rule | series | m, τ | parameter | N | pyunicorn | roadchaos | largest relative difference (measure) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    runs = [("fan", c, {"local_recurrence_rate": c[3]}, {"local_rr": c[3]}) for c in CASES]
    runs += [("adaptive", c, {"adaptive_neighborhood_size": c[3]}, {"neighbours": c[3]})
             for c in ADAPTIVE]
    for rule, (name, m, tau, value), theirs_rule, ours_rule in runs:
        x = data[name]
        t0 = time.perf_counter()
        theirs = pyunicorn_measures(x, m, tau, **theirs_rule)
        t1 = time.perf_counter()
        call = rc.fan_rqa if rule == "fan" else rc.adaptive_rqa
        ours = call(x, dim=m, delay=tau, profile="pyunicorn", **ours_rule)
        t2 = time.perf_counter()
        worst = max(MEASURES, key=lambda k: abs(ours[k] - theirs[k]) / max(abs(theirs[k]), 1e-300))
        rel = abs(ours[worst] - theirs[worst]) / max(abs(theirs[worst]), 1e-300)
        n = len(x) - (m - 1) * tau
        print(f"| {rule} | {name} | {m}, {tau} | {value} | {n} | {t1 - t0:.3f} s | {t2 - t1:.4f} s | {rel:.1e} ({worst}) |")
        entry = {"series": name, "dim": m, "delay": tau, "pyunicorn": theirs}
        if rule == "fan":
            stored["cases"].append({**entry, "local_rr": value})
        else:
            stored["adaptive"].append({**entry, "neighbours": value})
    if args.store:
        with open(STORED, "w") as fh:
            json.dump(stored, fh, indent=1)
            fh.write("\n")
        print(f"stored: {STORED}")


if __name__ == "__main__":
    main()
