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
