"""Each profile against the tool it reproduces, on the same float32-representable data, to the
tolerances docs/rqa.md states: AccRQA (all 9 measures equal), pyunicorn (11 measures; it adds
1e-8 to the denominators of its ratios, so agreement is 1e-12 on dense plots and a few 1e-9 on
sparse ones). Skipped, saying so, where a peer is not installed (scripts/python-setup.sh
installs both)."""

import numpy as np
import pytest

import roadchaos as rc

SERIES = ["rossler", "quarter_car", "noise", "ar1"]
# (m, tau, eps) per series: a few RR regimes, dense to sparse
SETTINGS = {
    "rossler": [(3, 6, 1.2), (2, 3, 0.4)],
    "quarter_car": [(2, 8, 0.05), (3, 4, 0.2)],
    "noise": [(1, 1, 0.05), (3, 1, 1.0)],
    "ar1": [(2, 1, 0.5), (4, 2, 2.0)],
}


def cases():
    for name in SERIES:
        for m, tau, eps in SETTINGS[name]:
            yield pytest.param(name, m, tau, eps, id=f"{name}-m{m}-tau{tau}-eps{eps}")


@pytest.mark.parametrize("name,m,tau,eps", list(cases()))
def test_accrqa_profile_equals_accrqa(request, name, m, tau, eps):
    accrqa = pytest.importorskip("accrqa", reason="AccRQA is not installed (pip install accrqa==1.0.3)")
    x = request.getfixturevalue(name)
    d, p = accrqa.accrqaDistance("euclidean"), accrqa.accrqaCompPlatform("cpu")
    det = accrqa.DET(x, tau, m, 2, np.array([eps]), d, calculate_ENTR=True, comp_platform=p, tidy_data=False).ravel()
    lam = accrqa.LAM(x, tau, m, 2, np.array([eps]), d, calculate_ENTR=True, comp_platform=p, tidy_data=False).ravel()
    theirs = {"DET": det[0], "L": det[1], "Lmax": det[2], "ENTR": det[3], "RR": det[4],
              "LAM": lam[0], "TT": lam[1], "Vmax": lam[2], "VENTR": lam[3]}
    ours = rc.rqa(x, dim=m, delay=tau, eps=eps, profile="accrqa")
    for k, v in theirs.items():
        assert ours[k] == pytest.approx(v, rel=1e-12, abs=1e-14), k


@pytest.mark.parametrize("name,m,tau,eps", list(cases()))
def test_pyunicorn_profile_matches_pyunicorn(request, name, m, tau, eps):
    pytest.importorskip("pyunicorn", reason="pyunicorn is not installed (pip install pyunicorn==1.0.0)")
    from pyunicorn.timeseries import RecurrencePlot

    x = request.getfixturevalue(name)
    rp = RecurrencePlot(x, dim=m, tau=tau, metric="euclidean", threshold=eps, silence_level=3)
    theirs = {"RR": rp.recurrence_rate(), "DET": rp.determinism(2), "L": rp.average_diaglength(2),
              "Lmax": rp.max_diaglength(), "ENTR": rp.diag_entropy(2), "LAM": rp.laminarity(2),
              "TT": rp.trapping_time(2), "Vmax": rp.max_vertlength(), "VENTR": rp.vert_entropy(2),
              "MRT": rp.mean_recurrence_time(1), "RTE": rp.white_vert_entropy(1)}
    ours = rc.rqa(x, dim=m, delay=tau, eps=eps, profile="pyunicorn")
    for k, v in theirs.items():
        # pyunicorn's ratios carry its + 1e-8 in the denominators (docs/rqa.md)
        assert ours[k] == pytest.approx(float(v), rel=1e-9, abs=1e-8), k


def test_other_profiles_differ_from_pyunicorn(rossler):
    """The profiles matter: on the same data the AccRQA and RecurrenceAnalysis.jl conventions
    give another DET than pyunicorn's (so the agreement above is not an accident of the
    data)."""
    pytest.importorskip("pyunicorn", reason="pyunicorn is not installed")
    from pyunicorn.timeseries import RecurrencePlot

    rp = RecurrencePlot(rossler, dim=3, tau=6, metric="euclidean", threshold=1.2, silence_level=3)
    for profile in ("accrqa", "recurrenceanalysis"):
        ours = rc.rqa(rossler, dim=3, delay=6, eps=1.2, profile=profile)
        assert abs(ours["DET"] - rp.determinism(2)) > 1e-6 or abs(ours["RR"] - rp.recurrence_rate()) > 1e-6


def _fan_cases():
    import json
    import os

    path = os.path.join(os.path.dirname(__file__), "data", "fan_pyunicorn.json")
    with open(path) as fh:
        return json.load(fh)


def _fan_series(stored):
    # the inputs of benches/compare/compare_fan.py (float32 values: pyunicorn computes in float32)
    from conftest import rossler_x

    return {"rossler": rossler_x(1500).astype(np.float32).astype(float),
            "sunspots": np.array(stored["sunspots"])}


def test_fan_equals_pyunicorn_stored_values():
    # a fixed amount of nearest neighbours (pyunicorn's local_recurrence_rate): every measure
    # equals the values pyunicorn 1.0.0 gave on the same inputs (benches/compare/compare_fan.py),
    # to its 1e-8 denominators
    stored = _fan_cases()
    data = _fan_series(stored)
    assert len(data["sunspots"]) == 309
    for case in stored["cases"]:
        x = data[case["series"]]
        ours = rc.fan_rqa(x, local_rr=case["local_rr"], dim=case["dim"], delay=case["delay"],
                          profile="pyunicorn")
        for k, v in case["pyunicorn"].items():
            assert ours[k] == pytest.approx(v, rel=1e-9, abs=1e-14), (case["series"], k)
        both = rc.fan_rqa(x, local_rr=case["local_rr"], dim=case["dim"], delay=case["delay"],
                          profile="pyunicorn", diagonals="both")
        assert both["RR"] == ours["RR"] and both["LAM"] == ours["LAM"]
    # the adaptive neighbourhood size (pyunicorn's adaptive_neighborhood_size)
    for case in stored["adaptive"]:
        x = data[case["series"]]
        ours = rc.adaptive_rqa(x, neighbours=case["neighbours"], dim=case["dim"],
                               delay=case["delay"], profile="pyunicorn")
        for k, v in case["pyunicorn"].items():
            assert ours[k] == pytest.approx(v, rel=1e-9, abs=1e-14), (case["series"], k)
        assert ours["RR_tau"]["recurrences"][ours["rows"] - 1] == 0  # the LOI: no recurrence


def test_fan_equals_pyunicorn_live(rossler):
    pyunicorn = pytest.importorskip("pyunicorn", reason="pyunicorn is not installed (pip install pyunicorn==1.0.0)")
    sm = pytest.importorskip("statsmodels.api", reason="statsmodels is not installed")
    from pyunicorn.timeseries import RecurrencePlot

    sun = sm.datasets.sunspots.load_pandas().data["SUNACTIVITY"].to_numpy()
    stored = _fan_cases()
    np.testing.assert_array_equal(sun.astype(np.float32).astype(float), stored["sunspots"])
    x = rossler[:800].astype(np.float32).astype(float)
    for data, m, tau, f in [(x, 3, 6, 0.07), (np.array(stored["sunspots"]), 2, 2, 0.08)]:
        rp = RecurrencePlot(data, dim=m, tau=tau, metric="euclidean", normalize=False,
                            local_recurrence_rate=f, silence_level=3)
        theirs = {"RR": rp.recurrence_rate(), "DET": rp.determinism(2), "LAM": rp.laminarity(2),
                  "L": rp.average_diaglength(2), "TT": rp.trapping_time(2),
                  "Lmax": rp.max_diaglength(), "Vmax": rp.max_vertlength()}
        ours = rc.fan_rqa(data, local_rr=f, dim=m, delay=tau, profile="pyunicorn")
        for k, v in theirs.items():
            assert ours[k] == pytest.approx(v, rel=1e-9, abs=1e-14), k
    assert pyunicorn.__version__
