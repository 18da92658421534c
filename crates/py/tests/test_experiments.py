"""The experiments from Python: Melnikov curves against the paper's numbers, trajectories
against a second solver and the sampling grid, sweeps and basins against their definitions,
and their argument errors."""

import json

import numpy as np
import pytest

import roadchaos as rc


def test_melnikov_curves_bracket_the_papers_points():
    # Eq. 18 as printed lies between the points '1' (a = 0.08) and '2' (0.12115) at omega = 1.5
    printed = rc.melnikov.critical(1.5, curve="printed")
    assert 0.08 < printed < 0.12115
    # the corrected curve is about a thousandth of it (docs/melnikov.md: 1.0e-4)
    corrected = rc.melnikov.critical(1.5)
    assert isinstance(corrected, float) and 0.5e-3 * printed < corrected < 1.1e-3 * printed
    grid = np.array([[1.0, 1.5], [2.0, 2.5]])
    values = rc.melnikov.critical(grid)
    assert values.shape == (2, 2) and values[0, 1] == corrected
    # Helmholtz-Thompson: a = (beta / (pi sqrt 2 ... )) closed form is in the library; here
    # the curve grows with the damping, linearly (the Melnikov criterion is linear in beta)
    h1 = rc.melnikov.critical(1.0, model="helmholtz", beta=0.1)
    h2 = rc.melnikov.critical(1.0, model="helmholtz", beta=0.2)
    assert h2 == pytest.approx(2 * h1, rel=1e-12)


def test_simulate_two_solvers_agree_and_the_grid_is_the_grid():
    a = rc.simulate(1.5, 0.08, duration=20.0, dt=0.01)
    b = rc.simulate(1.5, 0.08, duration=20.0, dt=0.01, solver="rk4", step=1e-3)
    assert np.allclose(a["t"], np.arange(2001) * 0.01, rtol=0, atol=1e-12)
    for k in ("y [a units]", "v [a units/tau]", "x2 [a units]", "dx2/dtau [a units/tau]"):
        assert np.max(np.abs(a[k] - b[k])) < 1e-8, k
    assert a["escaped_at"] is None and a["initial"] == [0.0, 0.0, 0.0, 0.0]
    # without forcing, rest stays rest exactly
    still = rc.simulate(1.5, 0.0, duration=5.0)
    assert all(np.all(still[k] == 0.0) for k in still if isinstance(still[k], np.ndarray) and k != "t")


def test_simulate_escape_event_and_frame():
    pd = pytest.importorskip("pandas")
    run = rc.simulate(1.0, 0.4, model="helmholtz", duration=200.0, as_frame=True)
    assert isinstance(run, pd.DataFrame)
    t_escape = run.attrs["escaped_at"]
    assert t_escape is not None and run["t"].iloc[-1] <= t_escape
    # the escape rule: x rises through 2 (twice the saddle)
    assert run.iloc[:, 1].max() < 2.0


def test_sweep_classes_and_determinism():
    omegas, amps = np.linspace(0.8, 1.6, 3), np.array([1e-4, 0.05, 0.4])
    one = rc.sweep(omegas, amps, time=300.0, threads=1)
    two = rc.sweep(omegas, amps, time=300.0, threads=2)
    for k in one:
        assert np.array_equal(np.asarray(one[k]), np.asarray(two[k]), equal_nan=k != "class"), k
    assert list(one["omega"]) == list(np.repeat(omegas, 3)) and list(one["a"]) == list(np.tile(amps, 3))
    cls = np.asarray(one["class"])
    # a tiny road leaves the car periodic (negative Lyapunov exponent), a large one lifts it out
    assert set(cls[::3]) == {"periodic"} and set(cls[2::3]) == {"escaped"}
    esc = cls == "escaped"
    assert np.all(np.isfinite(one["escape_time"][esc])) and np.all(np.isnan(one["lyapunov"][esc]))
    assert np.all(one["lyapunov"][cls == "periodic"] < 0)


def test_basin_without_forcing_is_the_well():
    q = np.linspace(-0.3, 0.3, 9)
    b = rc.basin(1.5, 0.0, q, q, time=30.0)
    assert b["escape_time"].shape == (9, 9) and b["in_well"].dtype == bool
    # unforced, a state inside the well stays: no escape time there
    assert np.all(np.isnan(b["escape_time"][b["in_well"]]))
    assert b["GIM"] == pytest.approx(1.0)


@pytest.mark.parametrize("call,error,words", [
    (lambda: rc.simulate(-1.0, 0.1), ValueError, "omega=-1.0: must be finite and > 0"),
    (lambda: rc.simulate(1.0, 0.1, initial=[0.0, 0.0]), ValueError, "2 components, the model has 4"),
    (lambda: rc.simulate(1.0, 0.1, solver="euler"), ValueError, "solver='euler'"),
    (lambda: rc.simulate(1.0, 0.1, model="duffing"), ValueError, "model='duffing'"),
    (lambda: rc.simulate(1.0, 0.1, dt=1e-9, duration=100.0), ValueError, "samples, more than"),
    (lambda: rc.simulate(1.0, 0.1, tolerance=1), TypeError, "unexpected keyword argument 'tolerance'"),
    (lambda: rc.sweep([], [0.1]), ValueError, "both need at least one value"),
    (lambda: rc.sweep([1.0], [0.1], time=-5.0), ValueError, "time=-5.0"),
    (lambda: rc.basin(1.0, 0.1, [0.0], [0.0], step=5.0, time=1.0), ValueError, "not one step would be taken"),
    (lambda: rc.melnikov.critical(1.0, curve="eq19"), ValueError, "curve='eq19'"),
])
def test_experiment_errors_name_the_value(call, error, words):
    with pytest.raises(error) as e:
        call()
    assert words in str(e.value)


HT_FILE = __import__("pathlib").Path(__file__).parents[3] / "models" / "helmholtz-thompson.toml"


def test_a_model_file_gives_the_built_in_models_results():
    grid = dict(time=300.0)
    built = rc.sweep([0.6, 0.85], np.linspace(0.01, 0.12, 6), model="helmholtz", **grid)
    from_file = rc.sweep([0.6, 0.85], np.linspace(0.01, 0.12, 6), model=str(HT_FILE), **grid)
    from_text = rc.sweep(
        [0.6, 0.85], np.linspace(0.01, 0.12, 6), model_text=HT_FILE.read_text(), **grid
    )
    for k in built:
        # NaN where a class has no value: equal to NaN here
        np.testing.assert_array_equal(np.asarray(built[k]), np.asarray(from_file[k]), err_msg=k)
        np.testing.assert_array_equal(np.asarray(built[k]), np.asarray(from_text[k]), err_msg=k)
    a = rc.simulate(0.85, 0.15, duration=300.0, model="helmholtz", beta=0.2)
    b = rc.simulate(0.85, 0.15, duration=300.0, model=HT_FILE, parameters={"beta": 0.2})
    assert a["escaped_at"] == pytest.approx(b["escaped_at"], rel=1e-9)


@pytest.mark.parametrize(
    "options, words",
    [
        (dict(model_text="[[state]]\nname = 'x'\nrate = 'v + y'\n"), "missing field"),
        (dict(model_text=HT_FILE.read_text().replace("x^2 + a", "xx + a")), "line 15, column"),
        (dict(model=str(HT_FILE), parameters={"btea": 0.2}), "no parameter \"btea\""),
        (dict(model=str(HT_FILE), beta=0.2), "parameters="),
        (dict(model="helmholtz", parameters={"beta": 0.2}), "a model file's"),
        (dict(model="no-such-file.toml"), "No such file"),
    ],
)
def test_bad_model_files_name_the_fault(options, words):
    with pytest.raises(ValueError, match=__import__("re").escape(words)):
        rc.simulate(0.85, 0.1, duration=1.0, **options)


DUFFING_FILE = HT_FILE.parent / "duffing-twin-well.toml"


def test_the_duffing_file_against_scipy():
    """The Duffing twin-well file against an independent integration of the same equations
    (SciPy's DOP853 at the same tolerances): a bounded orbit on the sampling grid, and the
    escape over the hilltop (x falling through 0) at the same time."""
    scipy_integrate = pytest.importorskip("scipy.integrate")
    delta = 0.25

    def rhs(t, y, omega, a):
        x, v = y
        return [v, -delta * v + x - x**3 + a * np.sin(omega * t)]

    for omega, a, bounded in [(1.2, 0.1, True), (1.0, 0.45, False)]:
        ours = rc.simulate(omega, a, model=DUFFING_FILE, initial=[1.0, 0.0], duration=100.0, dt=0.5,
                           rtol=1e-10, atol=1e-12)
        hill = lambda t, y, omega, a: -y[0]  # noqa: E731 - the file's escape margin
        hill.terminal, hill.direction = True, 1
        theirs = scipy_integrate.solve_ivp(rhs, (0.0, 100.0), [1.0, 0.0], method="DOP853", rtol=1e-10,
                                           atol=1e-12, t_eval=ours["t"], args=(omega, a),
                                           events=hill)
        if bounded:
            assert ours["escaped_at"] is None and theirs.t_events[0].size == 0
            assert np.max(np.abs(ours["x"] - theirs.y[0])) < 1e-6
        else:
            assert ours["escaped_at"] == pytest.approx(theirs.t_events[0][0], abs=1e-6)
            n = len(ours["t"])
            assert np.max(np.abs(ours["x"] - theirs.y[0][:n])) < 1e-6


TWIN = (HT_FILE.parent / "duffing-two-wells.toml").read_text()


def test_attractor_basin_of_the_unforced_twin_well():
    # mirrored grids, 0 not on them: (x, v) -> (-x, -v) swaps the two wells' basins
    q = np.linspace(-1.75, 1.75, 12)
    p = np.linspace(-1.1, 1.1, 12)
    b = rc.attractor_basin(1.2, 0.0, q, p, model_text=TWIN)
    assert b["label"].shape == (12, 12) and b["label"].dtype == np.int64
    assert b["fractions"].tolist() == [0.5, 0.5, 0.0]
    assert np.all(b["label"] != b["label"][::-1, ::-1])
    assert np.all(np.isnan(b["escape_time"]))
    bottoms = sorted(at["points"][0, 0] for at in b["attractors"])
    assert bottoms == pytest.approx([-1.0, 1.0], abs=1e-5)
    for at in b["attractors"]:
        assert at["kind"] == "periodic" and at["period"] == 1 and at["rotation"] is None
        # a focus: the largest exponent is -delta/2
        assert at["lyapunov"] == pytest.approx(-0.125, abs=2e-3)


def test_attractor_basin_is_the_same_on_any_thread_count():
    q, p = np.linspace(-1.8, 1.8, 16), np.linspace(-1.2, 1.2, 16)
    one = rc.attractor_basin(1.2, 0.12, q, p, model_text=TWIN, threads=1)
    two = rc.attractor_basin(1.2, 0.12, q, p, model_text=TWIN, threads=2)
    for k in ["label", "settled_after", "fractions", "standard_errors"]:
        np.testing.assert_array_equal(one[k], two[k], err_msg=k)
    assert one["S_b"] == two["S_b"] and one["S_b"] > 0.0
    assert len(one["attractors"]) == 2


@pytest.mark.parametrize("options, error, words", [
    (dict(tolerance=-1.0), ValueError, "tolerance=-1.0"),
    (dict(tolerence=1e-6), TypeError, "tolerence"),
    (dict(entropy_box=100), ValueError, "entropy_box"),
    (dict(max_periods=10**7), ValueError, "max_periods=10000000: must lie in (0, 1000000]"),
])
def test_attractor_basin_errors_name_the_value(options, error, words):
    with pytest.raises(error, match=__import__("re").escape(words)):
        rc.attractor_basin(1.2, 0.1, [0.5, 1.0], [0.0, 0.1], model_text=TWIN, **options)


def test_fractions_along_keeps_both_wells_and_adds_up():
    half = lambda h: np.linspace(-h, h, 13)[:-1] + h / 12
    f = rc.fractions_along(1.2, [0.0, 0.025, 0.05], half(1.8), half(1.2), model_text=TWIN)
    assert [(t["born"], t["died"]) for t in f["tracks"]] == [(0, None), (0, None)]
    shares = np.array([t["fraction"] for t in f["tracks"]])
    np.testing.assert_allclose(shares.sum(axis=0) + f["escaped"], 1.0, rtol=0, atol=1e-12)
    assert shares[:, 0].tolist() == [0.5, 0.5]
    assert f["a"].tolist() == [0.0, 0.025, 0.05] and f["omega"].tolist() == [1.2] * 3
    assert f["tracks"][0]["period"] == [1, 1, 1]
    b = rc.attractor_basin(1.2, 0.12, half(1.8), half(1.2), model_text=TWIN)
    assert b["wada"] is None, "two basins: no Wada test"
    assert b["uncertainty_exponent"] is None or b["uncertainty_exponent"] > 0.0


def test_attractor_basin_from_rest_shocks_and_step_sensitivity():
    q, p = np.linspace(-1.75, 1.75, 12), np.linspace(-1.1, 1.1, 12)
    b = rc.attractor_basin(1.2, 0.0, q, p, model_text=TWIN, shocks=True)
    # the file's rest state (1, 0) is the right well's bottom
    assert b["attractors"][b["from_rest"]]["points"][0, 0] == pytest.approx(1.0, abs=1e-5)
    sizes = [at["fatal_shock"]["size"] for at in b["attractors"]]
    # mirror images: the same size; a kick must carry at least the barrier's energy (sqrt 2 - 1)
    assert sizes[0] == pytest.approx(sizes[1], abs=1e-6) and sizes[0] > np.sqrt(2) - 1
    for k, at in enumerate(b["attractors"]):
        assert at["fatal_shock"]["to"] == 1 - k, "from one well's bottom into the other's basin"
    assert "step_sensitive" not in b
    f = rc.attractor_basin(1.2, 0.12, np.linspace(-1.8, 1.8, 20), np.linspace(-1.2, 1.2, 20),
                           model_text=TWIN, check_step=True)
    s = f["step_sensitive"]
    assert s.shape == (20, 20) and s.dtype == np.bool_
    assert f["step_sensitive_share"] == s.mean() and f["step_sensitive_share"] < 0.05
    # more runs at finer steps mark every cell the first one did, and maybe more
    more = rc.attractor_basin(1.2, 0.12, np.linspace(-1.8, 1.8, 20), np.linspace(-1.2, 1.2, 20),
                              model_text=TWIN, check_step=True, check_runs=3)
    assert np.all(more["step_sensitive"][s]) and more["step_sensitive_share"] >= f["step_sensitive_share"]
    with pytest.raises(ValueError, match="check_runs=3: an option of check_step=True"):
        rc.attractor_basin(1.2, 0.12, q, p, model_text=TWIN, check_runs=3)
    with pytest.raises(ValueError, match=r"check_runs=16: must lie in \[1, 15\]"):
        rc.attractor_basin(1.2, 0.12, q, p, model_text=TWIN, check_step=True, check_runs=16)
    along = rc.fractions_along(1.2, [0.0, 0.05], q, p, model_text=TWIN)
    right = [k for k, t in enumerate(along["tracks"]) if t["fraction"][0] == 0.5]
    assert along["from_rest"][0] in right


TWIN_WELLS = __import__("pathlib").Path(__file__).resolve().parents[3] / "models" / "duffing-two-wells.toml"


def test_sampled_basin_equals_the_command_line(cli, tmp_path):
    from conftest import assert_table_as_cli

    b = rc.sampled_basin(1.2, 0.12, (-1.8, 1.8), (-1.2, 1.2), 300, seed=5, model=str(TWIN_WELLS))
    out, table = tmp_path / "labels.csv", tmp_path / "attractors.csv"
    measures = json.loads(cli("basin", "--model", TWIN_WELLS, "--omega", 1.2, "--a", 0.12,
                              "--attractors", table, "--samples", 300, "--seed", 5,
                              "--y0", "-1.8:1.8", "--v0", "-1.2:1.2", "--out", out))
    assert_table_as_cli(b["states"], out)
    names = [f"A{k}" for k in range(len(b["attractors"]))] + ["escaped"]
    for name, f, se in zip(names, b["fractions"], b["standard_errors"]):
        assert measures["fractions"][name]["fraction"] == f
        assert measures["fractions"][name]["standard_error"] == se
    # the binomial standard error of each fraction
    n = len(b["states"]["label"])
    np.testing.assert_allclose(b["standard_errors"], np.sqrt(b["fractions"] * (1 - b["fractions"]) / n),
                               rtol=1e-15)


def test_sampled_basin_refusals():
    with pytest.raises(ValueError, match="samples=0"):
        rc.sampled_basin(1.2, 0.0, (-1.0, 1.0), (-1.0, 1.0), 0)
    with pytest.raises(ValueError, match="samples=10"):
        rc.sampled_basin(1.2, 0.0, (1.0, -1.0), (-1.0, 1.0), 10)
