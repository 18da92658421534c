"""surrogate_test: the rank p-values on series whose answer is known, reproducibility by seed
and over thread counts, the surrogates' own columns, and the argument errors."""

import numpy as np
import pytest

import roadchaos as rc


def logistic(n, z=0.4):
    out = np.empty(n)
    for i in range(n):
        z = 4.0 * z * (1.0 - z)
        out[i] = z
    return out


def test_a_deterministic_map_beats_every_shuffle():
    # the library's own doctest, through Python: a logistic map has more determinism than any
    # shuffle of its values, so DET's p_greater is the smallest possible, 1 / (n + 1)
    t = rc.surrogate_test(logistic(400), 19, dim=2, delay=1, eps=0.1, kind="shuffle")
    det = t["measures"]["DET"]
    assert det["p_greater"] == 1 / 20 and det["p_two_sided"] == 2 / 20
    direct = rc.rqa(logistic(400), dim=2, delay=1, eps=0.1)
    assert t["observed"] == {k: direct[k] for k in (*rc.MEASURES, "epsilon")}
    assert isinstance(t["observed"]["Lmax"], int)
    s = t["surrogates"]
    assert len(s["seed"]) == 19 and np.all(s["DET"] < det["observed"])
    assert det["mean"] == pytest.approx(s["DET"].mean(), rel=1e-12)
    assert det["std"] == pytest.approx(s["DET"].std(ddof=1), rel=1e-12)
    assert np.allclose(det["quantiles"], np.quantile(s["DET"], t["quantile_levels"]), rtol=1e-12)
    assert det["z"] == pytest.approx((det["observed"] - det["mean"]) / det["std"], rel=1e-12)
    assert np.all(np.isnan(s["spectral_error"]) == False)  # noqa: E712 (a series kind)


def test_same_seed_same_test_any_threads():
    x = np.random.default_rng(3).standard_normal(500)
    a = rc.surrogate_test(x, 9, dim=2, delay=2, rr=0.05, kind="iaaft", seed=5, threads=1)
    b = rc.surrogate_test(x, 9, dim=2, delay=2, rr=0.05, kind="iaaft", seed=5, threads=2)
    c = rc.surrogate_test(x, 9, dim=2, delay=2, rr=0.05, kind="iaaft", seed=6)
    for k in a["surrogates"]:
        assert np.array_equal(a["surrogates"][k], b["surrogates"][k]), k
    assert not np.array_equal(a["surrogates"]["DET"], c["surrogates"]["DET"])
    # IAAFT keeps the values: the RR target is met on every surrogate
    assert np.all(a["surrogates"]["RR"] >= 0.05) and np.all(a["surrogates"]["iterations"] >= 1)


def test_a_series_is_surrogated_as_a_series_whatever_its_dtype():
    # float32 and list input are the same 1-D series: the same surrogates, not surrogates of
    # the embedded coordinates
    x = np.random.default_rng(4).standard_normal(300).astype(np.float32)
    a = rc.surrogate_test(x.astype(np.float64), 5, dim=2, delay=3, eps=0.5, kind="phase")
    for other in (x, list(x.astype(np.float64))):
        b = rc.surrogate_test(other, 5, dim=2, delay=3, eps=0.5, kind="phase")
        for k in a["surrogates"]:
            assert np.array_equal(a["surrogates"][k], b["surrogates"][k]), k


def test_twin_surrogates_of_points():
    x = logistic(600)
    pts = np.stack([x[:-1], x[1:]], axis=1)
    t = rc.surrogate_test(pts, 5, eps=0.05, kind="twin")
    assert t["points_with_twins"] is not None and 0 < t["points_with_twins"] <= len(pts)
    assert np.all(np.isnan(t["surrogates"]["spectral_error"]))


@pytest.mark.parametrize("call,words", [
    (lambda x: rc.surrogate_test(x, 0, eps=0.1), "n=0: a test needs at least 1 surrogate"),
    (lambda x: rc.surrogate_test(x, 5, eps=0.1, kind="bootstrap"), "kind='bootstrap'"),
    (lambda x: rc.surrogate_test(x, 5, eps=0.1, kind="block-shuffle"), "needs block_len"),
    (lambda x: rc.surrogate_test(x, 5, eps=0.1, block_len=4), "is for kind='block-shuffle'"),
    (lambda x: rc.surrogate_test(x, 5, eps=0.1, iaaft_iterations=0), "at least 1 iteration"),
])
def test_surrogate_errors_name_the_value(call, words):
    with pytest.raises(ValueError) as e:
        call(logistic(200))
    assert words in str(e.value)
