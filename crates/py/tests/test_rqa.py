"""The package's RQA functions: each profile against a direct NumPy implementation of the
definitions (docs/rqa.md's conventions table), the input forms (float32, strided and Fortran
arrays, lists), the histograms, the matrix, RR(eps) and the exact-RR epsilon, windows,
determinism over thread counts, and the argument errors."""

import numpy as np
import pytest

import roadchaos as rc

# the conventions of each profile: (strict <, Theiler window of RR, of diagonals, of verticals)
PROFILES = {
    "paper": (False, 0, 0, 0),
    "accrqa": (False, 0, 0, 0),
    "pyunicorn": (True, 0, 1, 0),
    "recurrenceanalysis": (False, 1, 1, 1),
    "pyrqa": (False, 0, 1, 0),
}


def embed(x, m, tau):
    n = len(x) - (m - 1) * tau
    return np.stack([x[d * tau: d * tau + n] for d in range(m)], axis=1)


def runs(v):
    """Lengths of the runs of True in a 1-D boolean array."""
    padded = np.concatenate([[False], v, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return edges[1::2] - edges[0::2]


def naive(x, m, tau, eps, profile, lmin=2, vmin=2):
    """RR, DET, L, Lmax, LAM, TT, Vmax from the full matrix, by the definitions."""
    strict, w_rr, w_d, w_v = PROFILES[profile]
    p = embed(x, m, tau)
    n = len(p)
    d = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(axis=2))
    r = d < eps if strict else d <= eps
    i, j = np.indices((n, n))
    far = np.abs(i - j) >= w_rr
    rr = r[far].sum() / far.sum()
    lines = []
    longest = 0
    for k in range(-(n - 1), n):
        if abs(k) < w_d:
            continue
        ls = runs(np.diagonal(r, k))
        lines.extend(ls)
        if k != 0 and len(ls):
            longest = max(longest, ls.max())
    lines = np.array(lines)
    det = lines[lines >= lmin].sum() / lines.sum()
    rv = r & (np.abs(i - j) >= w_v)
    vert = np.concatenate([runs(rv[:, c]) for c in range(n)])
    lam = vert[vert >= vmin].sum() / vert.sum()
    return {"RR": rr, "DET": det, "L": lines[lines >= lmin].mean(), "Lmax": longest,
            "LAM": lam, "TT": vert[vert >= vmin].mean(), "Vmax": vert.max()}


@pytest.mark.parametrize("profile", list(PROFILES))
@pytest.mark.parametrize("engine", ["matrix-free", "dense"])
def test_every_profile_follows_the_definitions(rossler, noise, profile, engine):
    for x, m, tau, eps in [(rossler[:400], 3, 6, 1.2), (noise[:300], 2, 1, 0.4)]:
        ours = rc.rqa(x, dim=m, delay=tau, eps=eps, profile=profile, engine=engine)
        for k, v in naive(x, m, tau, eps, profile).items():
            assert ours[k] == pytest.approx(v, rel=1e-12), (profile, k)


def test_histograms_give_the_measures(rossler):
    r = rc.rqa(rossler, dim=3, delay=6, eps=1.2, lmin=3, vmin=4)
    h = r["histograms"]
    lengths = np.arange(len(h["diagonal"]))
    assert h["diagonal"].dtype == np.uint64 and h["diagonal"][0] == 0
    det = (lengths * h["diagonal"])[3:].sum() / (lengths * h["diagonal"]).sum()
    lam = (lengths * h["vertical"])[4:].sum() / (lengths * h["vertical"]).sum()
    assert r["DET"] == pytest.approx(det, rel=1e-13)
    assert r["LAM"] == pytest.approx(lam, rel=1e-13)
    assert r["RR"] == pytest.approx(r["recurrences"] / r["cells"], rel=1e-15)
    assert isinstance(r["Lmax"], int) and isinstance(r["NMPRT"], int)
    assert set(rc.MEASURES) <= set(r)


def test_input_forms_give_the_same_analysis(rossler):
    base = rc.rqa(rossler, dim=3, delay=6, eps=1.2)
    # float32 (the data are float32-representable), a list, strided views, Fortran order
    assert rc.rqa(rossler.astype(np.float32), dim=3, delay=6, eps=1.2) == _same(base)
    assert rc.rqa(list(rossler), dim=3, delay=6, eps=1.2) == _same(base)
    doubled = np.repeat(rossler, 2)
    assert rc.rqa(doubled[::2], dim=3, delay=6, eps=1.2) == _same(base)
    pts = embed(rossler, 3, 6)
    for a in (pts, np.asfortranarray(pts), pts.astype(np.float32), np.ascontiguousarray(pts[:, ::-1])[:, ::-1]):
        assert rc.rqa(a, eps=1.2) == _same(base)


class _same:
    """Equality of two analyses, histograms and the RR_tau table compared as arrays."""

    def __init__(self, a):
        self.a = a

    def __eq__(self, b):
        ha, hb = self.a["histograms"], b["histograms"]
        ta, tb = self.a["RR_tau"], b["RR_tau"]
        rest = lambda d: {k: v for k, v in d.items() if k not in ("histograms", "RR_tau")}
        return rest(self.a) == rest(b) and ha["loi_line"] == hb["loi_line"] and all(
            np.array_equal(ha[k], hb[k]) for k in ("diagonal", "vertical", "white")) and all(
            np.array_equal(ta[k], tb[k]) for k in ta)


def test_thread_counts_give_identical_results(ar1):
    one = rc.rqa(ar1, dim=3, delay=2, rr=0.05, threads=1)
    assert rc.rqa(ar1, dim=3, delay=2, rr=0.05, threads=3) == _same(one)
    assert rc.rqa(ar1, dim=3, delay=2, rr=0.05) == _same(one)


def test_threshold_rules(rossler):
    x = rossler[:600]
    std = rc.rqa(x, eps_std=0.1)
    assert std["epsilon"] == pytest.approx(0.1 * x.std(), rel=1e-12)
    pts = x[:, None]
    diam = np.abs(pts - pts.T).max()
    assert rc.rqa(x, eps_diameter=0.05)["epsilon"] == pytest.approx(0.05 * diam, rel=1e-12)
    target = rc.rqa(x, dim=2, delay=3, rr=0.07)
    assert target["RR"] >= 0.07
    below = rc.rqa(x, dim=2, delay=3, eps=np.nextafter(target["epsilon"], 0))
    assert below["RR"] < 0.07
    assert rc.epsilon_for_recurrence_rate(x, 0.07, dim=2, delay=3) == target["epsilon"]


def test_recurrence_rates_and_matrix(rossler):
    x = rossler[:300]
    eps = [0.2, 1.0, 0.5]
    rates = rc.recurrence_rates(x, eps, dim=3, delay=6)
    for e, r in zip(eps, rates):
        R, used = rc.recurrence_matrix(x, dim=3, delay=6, eps=e)
        assert used == e and R.dtype == bool and R.shape == (288, 288)
        assert r == pytest.approx(R.mean(), rel=1e-14)
        assert rc.rqa(x, dim=3, delay=6, eps=e)["RR"] == pytest.approx(R.mean(), rel=1e-14)
        p = embed(x, 3, 6)
        assert np.array_equal(R, np.sqrt(((p[:, None] - p[None]) ** 2).sum(-1)) <= e)
        packed, _ = rc.recurrence_matrix(x, dim=3, delay=6, eps=e, packed=True)
        assert np.array_equal(packed, np.packbits(R, axis=1))
    strict = rc.recurrence_rates(x, [1.0], dim=3, delay=6, strict=True, theiler=1)
    R, _ = rc.recurrence_matrix(x, dim=3, delay=6, eps=1.0, strict=True)
    n = len(R)
    assert strict[0] == pytest.approx((R.sum() - n) / (n * n - n), rel=1e-14)


def test_cross_and_joint(rossler, noise):
    x, y = rossler[:300], rossler[150:420]
    c = rc.cross_rqa(x, y, dim=2, delay=3, eps=0.5, theiler=0)
    R, _ = rc.recurrence_matrix(x, y, dim=2, delay=3, eps=0.5)
    assert R.shape == (297, 267) and (c["rows"], c["cols"]) == R.shape
    assert c["RR"] == pytest.approx(R.mean(), rel=1e-14)
    j = rc.joint_rqa(x, noise[:300], dim=2, delay=3, eps=0.5)
    Rj, _ = rc.recurrence_matrix(x, noise[:300], dim=2, delay=3, eps=0.5, joint=True)
    Rx, _ = rc.recurrence_matrix(x, dim=2, delay=3, eps=0.5)
    Ry, _ = rc.recurrence_matrix(noise[:300], dim=2, delay=3, eps=0.5)
    assert np.array_equal(Rj, Rx & Ry)
    assert j["RR"] == pytest.approx(Rj.mean(), rel=1e-14)


def test_windows(rossler):
    w = rc.windowed_rqa(rossler, 400, 200, dim=2, delay=3, eps=0.5)
    starts = list(range(0, len(rossler) - 3 - 400 + 1, 200))
    assert list(w["start"]) == starts and list(w["end"]) == [s + 400 for s in starts]
    for k, s in enumerate(starts):
        one = rc.rqa(rossler[s: s + 400 + 3], dim=2, delay=3, eps=0.5)
        for m in rc.MEASURES:
            assert w[m][k] == one[m], (k, m)
    pd = pytest.importorskip("pandas")
    f = rc.windowed_rqa(rossler, 400, 200, dim=2, delay=3, eps=0.5, as_frame=True)
    assert isinstance(f, pd.DataFrame) and len(f) == len(starts)
    assert f["Lmax"].dtype == np.uint64 and f["DET"].dtype == np.float64


@pytest.mark.parametrize("call,error,words", [
    (lambda x: rc.rqa(x, eps=-1.0), ValueError, "eps=-1.0: must be finite and > 0"),
    (lambda x: rc.rqa(x, eps=float("nan")), ValueError, "eps=nan"),
    (lambda x: rc.rqa(x, rr=1.5), ValueError, "rr=1.5: must be in (0, 1]"),
    (lambda x: rc.rqa(x), TypeError, "give a threshold"),
    (lambda x: rc.rqa(x, eps=1.0, rr=0.1), TypeError, "give one threshold rule"),
    (lambda x: rc.rqa(x, eps=1.0, epsilon=2), TypeError, "unexpected keyword argument 'epsilon'"),
    (lambda x: rc.rqa(x, eps=1.0, profile="crp"), ValueError, "profile='crp': must be one of"),
    (lambda x: rc.rqa(x, eps=1.0, norm="l2"), ValueError, "norm='l2'"),
    (lambda x: rc.rqa(x, eps=1.0, lmin=0), ValueError, "lmin=0: lines are at least 1 long"),
    (lambda x: rc.rqa(x, eps=1.0, theiler=-1), ValueError, "theiler=-1: must be an integer >= 0"),
    (lambda x: rc.rqa(x, eps=1.0, theiler=10_000), ValueError, "theiler_rr=10000: it leaves no cell"),
    (lambda x: rc.rqa(x, eps=1.0, dim=0), ValueError, "dim, delay=(0, 1): both must be >= 1"),
    (lambda x: rc.rqa(x, eps=1.0, dim=2000), ValueError, "needs"),
    (lambda x: rc.rqa(x, eps=1.0, threads=0), ValueError, "threads=0"),
    (lambda x: rc.rqa(np.zeros((3, 2, 2)), eps=1.0), ValueError, "3 dimensions"),
    (lambda x: rc.rqa(np.array([1.0, np.inf]), eps=1.0), ValueError, "non-finite value inf at point 1"),
    (lambda x: rc.rqa(["a", "b"], eps=1.0), TypeError, "x: not an array of numbers"),
    (lambda x: rc.rqa(np.zeros((5, 2)), eps=1.0, dim=2), ValueError, "2-D, one point per row"),
    (lambda x: rc.windowed_rqa(x, 1, 1, eps=1.0), ValueError, "a window holds at least 2 points"),
    (lambda x: rc.joint_rqa(x, x[:10], eps=1.0), ValueError, "do not match"),
    (lambda x: rc.recurrence_rates(x, [0.1, -2.0]), ValueError, "eps=-2.0"),
    (lambda x: rc.recurrence_matrix(x, eps=1.0, max_bytes=100), MemoryError, "max_bytes=100"),
])
def test_argument_errors_name_the_value(rossler, call, error, words):
    with pytest.raises(error) as e:
        call(rossler)
    assert words in str(e.value)


def test_windowed_cross_and_joint_equal_each_window():
    # the windows of cross and joint recurrence are cross_rqa and joint_rqa of the two slices
    t = 0.07 * np.arange(900)
    x, y = np.sin(t), np.cos(1.3 * t)
    for key, whole in (("cross", rc.cross_rqa), ("joint", rc.joint_rqa)):
        w = rc.windowed_rqa(x, 300, 200, eps=0.1, dim=2, delay=3, **{key: y})
        assert w["start"].tolist() == [0, 200, 400]
        for k, start in enumerate(w["start"]):
            # a window of 300 embedded points holds 303 samples at m = 2, tau = 3
            a = whole(x[start:start + 303], y[start:start + 303], eps=0.1, dim=2, delay=3)
            assert w["DET"][k] == a["DET"] and w["epsilon"][k] == a["epsilon"], (key, k)
    with pytest.raises(ValueError, match="give one of them"):
        rc.windowed_rqa(x, 300, 200, eps=0.1, cross=y, joint=y)


def test_rr_tau_equals_the_command_line(rossler, cli, tmp_path):
    # the tau-recurrence rate: the command line's --rr-tau table, tau >= 0 for auto recurrence
    # and every diagonal for cross recurrence; 1 at tau = 0
    from conftest import assert_table_as_cli

    x, y = rossler[:400], rossler[400:700]
    px, py_ = tmp_path / "x.csv", tmp_path / "y.csv"
    px.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    py_.write_text("y\n" + "\n".join(repr(float(v)) for v in y) + "\n")
    out = tmp_path / "tau.csv"
    cli("rqa", px, "--column", 1, "--dim", 3, "--delay", 6, "--eps", 1.0, "--rr-tau", out)
    auto = rc.rqa(x, dim=3, delay=6, eps=1.0)["RR_tau"]
    assert_table_as_cli(auto, out)
    assert auto["tau [samples]"][0] == 0 and auto["RR_tau [1]"][0] == 1.0
    cli("rqa", px, "--column", 1, "--dim", 3, "--delay", 6, "--eps", 1.0, "--cross", py_,
        "--rr-tau", out)
    cross = rc.cross_rqa(x, y, dim=3, delay=6, eps=1.0)["RR_tau"]
    assert_table_as_cli(cross, out)
    assert cross["tau [samples]"][0] == -(len(x) - 12) + 1


def test_skeleton_equals_the_command_line(rossler, cli, tmp_path):
    # the skeleton's measures: the command line's --skeleton, bit for bit (read from its CSV)
    import io

    x = rossler[:500]
    px = tmp_path / "x.csv"
    px.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    text = cli("rqa", px, "--column", 1, "--dim", 3, "--delay", 6, "--eps", 1.0, "--skeleton",
               "--format", "csv")
    header, row = io.StringIO(text).read().splitlines()[:2]
    theirs = dict(zip(header.split(","), row.split(",")))
    ours = rc.rqa(x, dim=3, delay=6, eps=1.0, skeleton=True)
    whole = rc.rqa(x, dim=3, delay=6, eps=1.0)
    for k in rc.MEASURES:
        assert float(theirs[k]) == ours[k], k
    assert ours["recurrences"] < whole["recurrences"] and ours["L"] > whole["L"]
    py_ = tmp_path / "y.csv"
    y = np.cos(0.1 * np.arange(500))
    py_.write_text("y\n" + "\n".join(repr(float(v)) for v in y) + "\n")
    text = cli("rqa", px, "--column", 1, "--dim", 3, "--delay", 6, "--eps", 1.0, "--joint", py_,
               "--skeleton", "--format", "csv")
    header, row = io.StringIO(text).read().splitlines()[:2]
    theirs = dict(zip(header.split(","), row.split(",")))
    ours = rc.joint_rqa(x, y, dim=3, delay=6, eps=1.0, skeleton=True)
    for k in rc.MEASURES:
        assert float(theirs[k]) == ours[k], k


def test_skeleton_refusals(rossler):
    with pytest.raises(MemoryError, match="diagonal lines"):
        rc.rqa(rossler[:300], dim=3, delay=6, eps=1.0, skeleton=True, max_bytes=10)
    with pytest.raises(ValueError, match="does not apply with skeleton=True"):
        rc.rqa(rossler[:300], dim=3, delay=6, eps=1.0, skeleton=True, engine="dense")
    # options that do not apply: unexpected keywords
    with pytest.raises(TypeError, match="max_bytes"):
        rc.rqa(rossler[:300], dim=3, delay=6, eps=1.0, max_bytes=10)
    with pytest.raises(TypeError, match="skeleton"):
        rc.cross_rqa(rossler[:300], rossler[300:600], dim=3, delay=6, eps=1.0, skeleton=True)


def test_thresholds_equal_their_single_calls_and_the_command_line(rossler, cli, tmp_path):
    # every row is rqa (cross_rqa) at its threshold bit for bit, and the command line's row of
    # --eps a,b,... read from its CSV
    import io

    x, y = rossler[:600], rossler[600:900]
    eps = [1.5, 0.4, 0.8]
    t = rc.rqa_thresholds(x, eps=eps, dim=3, delay=6, profile="recurrenceanalysis")
    assert list(t)[:4] == ["epsilon", "recurrences", "cells", "RR"]
    for k, e in enumerate(eps):
        one = rc.rqa(x, eps=e, dim=3, delay=6, profile="recurrenceanalysis")
        for m in rc.MEASURES + ("epsilon", "recurrences", "cells"):
            assert t[m][k] == one[m], (e, m)
    c = rc.rqa_thresholds(x, eps_std=[0.1, 0.3], cross=y, dim=3, delay=6, theiler=0)
    np.testing.assert_array_equal(c["fraction_of_std"], [0.1, 0.3])
    for k, f in enumerate([0.1, 0.3]):
        one = rc.cross_rqa(x, y, eps_std=f, dim=3, delay=6, theiler=0)
        assert all(c[m][k] == one[m] for m in rc.MEASURES), f
    assert t["Lmax"].dtype == np.uint64 and t["RR"].dtype == np.float64
    px = tmp_path / "x.csv"
    px.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    text = cli("rqa", px, "--column", 1, "--dim", 3, "--delay", 6, "--eps", "1.5,0.4,0.8",
               "--profile", "recurrenceanalysis", "--format", "csv")
    lines = io.StringIO(text).read().splitlines()
    header = lines[0].split(",")
    for k, row in enumerate(lines[1:]):
        theirs = dict(zip(header, row.split(",")))
        for m in rc.MEASURES:
            assert float(theirs[m]) == t[m][k], (k, m)


def test_threshold_grid_refusals(rossler):
    x = rossler[:300]
    with pytest.raises(ValueError, match="give at least one threshold"):
        rc.rqa_thresholds(x, eps=[], dim=3, delay=6)
    with pytest.raises(ValueError, match="must be a sequence of numbers"):
        rc.rqa_thresholds(x, eps=0.1, dim=3, delay=6)
    with pytest.raises(ValueError, match="finite and > 0"):
        rc.rqa_thresholds(x, eps=[0.1, float("nan")], dim=3, delay=6)
    with pytest.raises(ValueError, match=r"\(0, 1\]"):
        rc.rqa_thresholds(x, rr=[0.1, 1.5], dim=3, delay=6)
    with pytest.raises(TypeError, match="give one threshold rule"):
        rc.rqa_thresholds(x, eps=[0.1], rr=[0.1], dim=3, delay=6)
    with pytest.raises(TypeError, match="'engine'"):
        rc.rqa_thresholds(x, eps=[0.1], dim=3, delay=6, engine="dense")
    with pytest.raises(MemoryError, match="max_bytes"):
        rc.rqa_thresholds(x, eps=[0.1, 0.2], dim=3, delay=6, max_bytes=1000)


def test_neighbour_rules_and_their_refusals(rossler):
    # exactly k recurrences per column with a fixed amount of nearest neighbours; pyunicorn's
    # local_rr is k = floor(f (N - 1)); the adaptive size links each point to >= k others
    x = rossler[:400]
    a = rc.fan_rqa(x, neighbours=12, dim=3, delay=6)
    n = a["rows"]
    assert a["recurrences"] == 12 * n and a["RR"] == 12 / n
    b = rc.fan_rqa(x, local_rr=12.5 / (n - 1), dim=3, delay=6)
    assert b["recurrences"] == a["recurrences"] and b["DET"] == a["DET"]
    c = rc.adaptive_rqa(x, neighbours=12, dim=3, delay=6)
    assert c["recurrences"] >= 12 * n and c["recurrences"] % 2 == 0
    with pytest.raises(ValueError, match="give one"):
        rc.fan_rqa(x, neighbours=3, local_rr=0.1, dim=3, delay=6)
    with pytest.raises(ValueError, match=r"\(0, 1\)"):
        rc.fan_rqa(x, local_rr=1.5, dim=3, delay=6)
    with pytest.raises(ValueError, match="need 1 <= k"):
        rc.adaptive_rqa(x, neighbours=n, dim=3, delay=6)
    with pytest.raises(TypeError, match="'local_rr'"):
        rc.adaptive_rqa(x, local_rr=0.1, dim=3, delay=6)
    with pytest.raises(TypeError, match="'eps'"):
        rc.fan_rqa(x, neighbours=3, eps=0.1, dim=3, delay=6)
    with pytest.raises(ValueError, match="diagonals"):
        rc.fan_rqa(x, neighbours=3, dim=3, delay=6, diagonals="lower")
