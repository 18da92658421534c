"""invariants: the known exponents and dimensions of maps, nolds' divergence curve and
correlation sums on the same settings, the command line's summary and tables bit for bit."""

import json

import numpy as np
import pytest

import roadchaos as rc
from conftest import assert_table_as_cli


def henon(n):
    x, y, out = 0.1, 0.0, []
    for i in range(n + 500):
        x, y = 1.0 - 1.4 * x * x + y, 0.3 * x
        if i >= 500:
            out.append(x)
    return np.array(out)


def test_henon_exponent_and_dimension():
    # lambda_1 = 0.419 (both methods within 5 %), D2 = 1.22 in two dimensions (within 3 %)
    r = rc.invariants(henon(5000), dim=2, delay=1, dims=[2])
    for method in ("rosenstein", "kantz"):
        assert r[method]["exponent"] == pytest.approx(0.419, rel=0.05), method
        assert r[method]["fit"]["r2"] > 0.999
    (d,) = r["correlation"]["dimensions"]
    assert d["m"] == 2 and d["D2"] == pytest.approx(1.22, rel=0.03)
    assert r["curves"]["step [samples]"].dtype == np.int64


def test_rosenstein_curve_equals_nolds():
    nolds = pytest.importorskip("nolds")
    x = henon(1500)
    # nolds leaves out |i - j| <= min_tsep and follows trajectory_len points (steps 0 ... len - 1)
    _, (ks, div, _) = nolds.lyap_r(x, emb_dim=2, lag=1, min_tsep=5, trajectory_len=16,
                                   fit="poly", debug_data=True)
    ours = rc.invariants(x, dim=2, delay=1, norm="euclidean", theiler=6, horizon=15,
                         methods=["rosenstein"])
    np.testing.assert_array_equal(ks, np.arange(16))
    curve = ours["curves"]["rosenstein_ln_distance [ln data units]"]
    np.testing.assert_allclose(curve, div, rtol=1e-12)


def test_correlation_sums_equal_nolds():
    nolds = pytest.importorskip("nolds")
    x = henon(1200)
    ours = rc.invariants(x, dim=2, delay=1, norm="euclidean", theiler=1, methods=["correlation"],
                         dims=[2], decades=2)
    eps = ours["sums"]["epsilon [data units]"]
    c = ours["sums"]["C_m2 [1]"]
    _, (log_r, log_c, _) = nolds.corr_dim(x, 2, rvals=eps, fit="poly", debug_data=True)
    # nolds counts each point with itself too: C + n / (n (n - 1)) over the n = 1199 vectors
    n = len(x) - 1
    np.testing.assert_allclose(np.exp(log_r), eps[c > 0], rtol=1e-15)
    np.testing.assert_allclose(np.exp(log_c), c[c > 0] + 1 / (n - 1), rtol=1e-12)


def test_invariants_equal_the_command_line(cli, tmp_path):
    x = henon(2000)
    path = tmp_path / "x.csv"
    path.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    curves, sums = tmp_path / "div.csv", tmp_path / "c.csv"
    out = json.loads(cli("invariants", path, "--column", 1, "--dim", 2, "--delay", 1,
                         "--dt", 0.5, "--curves", curves, "--sums", sums))
    ours = rc.invariants(x, dim=2, delay=1, dt=0.5)
    for key in ("theiler", "horizon", "norm", "dt", "scaling_rule", "rosenstein", "kantz",
                "correlation"):
        assert ours[key] == out[key], key
    assert_table_as_cli(ours["curves"], curves)
    assert_table_as_cli(ours["sums"], sums)


def test_invariants_refusals():
    x = henon(300)
    with pytest.raises(ValueError, match="kantz_eps.*applies to kantz"):
        rc.invariants(x, methods=["rosenstein"], kantz_eps=0.1)
    with pytest.raises(ValueError, match="methods"):
        rc.invariants(x, methods=["lyapunov"])
    with pytest.raises(ValueError, match="horizon: applies to rosenstein or kantz"):
        rc.invariants(x, methods=["correlation"], horizon=10)
    with pytest.raises(ValueError, match="dt = -1"):
        rc.invariants(x, dt=-1.0)
    with pytest.raises(ValueError, match=r"dimensions \[3, 2\]"):
        rc.invariants(x, dims=[3, 2])
    with pytest.raises(ValueError, match="scaling rule"):
        rc.invariants(x, saturation=2.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'window'"):
        rc.invariants(x, window=3)

