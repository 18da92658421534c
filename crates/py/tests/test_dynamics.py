"""continuation, bifurcation_diagram, simulate(spectrum=True) and embedding: against the
command line on the same inputs (its tables column by column, every number as it writes it;
its sidecars' numbers bit for bit), against closed forms, and their refusals."""

import json

import numpy as np
import pytest

import roadchaos as rc
from conftest import assert_table_as_cli

HELMHOLTZ_PD = dict(model="helmholtz", omega=0.8, switch="period-doubling")


@pytest.fixture(scope="module")
def cascade():
    return rc.continuation(0.01, 0.11, **HELMHOLTZ_PD)


def test_continuation_locates_the_period_doublings_and_switches(cascade):
    kinds = [s["kind"] for s in cascade["special_points"]]
    assert kinds.count("period-doubling") == 1 and kinds.count("fold") == 2
    pd = next(s for s in cascade["special_points"] if s["kind"] == "period-doubling")
    branch = cascade["branch"]
    at = branch["a [forcing amplitude]"][np.array(branch["point"]) == "period-doubling"]
    assert at.tolist() == [pd["parameter"]]
    # a multiplier on -1 there, to the location's tolerance
    row = np.array(branch["point"]) == "period-doubling"
    m = branch["multiplier_1_re [1]"][row][0], branch["multiplier_2_re [1]"][row][0]
    assert min(abs(v + 1.0) for v in m) < 1e-6
    assert cascade["ended"].startswith("passed end=0.11")
    doubled = cascade["switched"]
    assert doubled["periods"] == 2 and doubled["switched_at"][:2] == ("period-doubling", pd["parameter"])
    # the doubled orbit doubles again, later along the cascade
    assert doubled["special_points"][0]["parameter"] > pd["parameter"]


def test_continuation_equals_the_command_line(cascade, cli, tmp_path):
    main, switched = tmp_path / "p1.csv", tmp_path / "p2.csv"
    cli("continue", "--model", "helmholtz", "--parameter", "a", "--omega", "0.8", "--from", "0.01",
        "--to", "0.11", "--switch", "period-doubling", "--out", main, "--switch-out", switched)
    assert_table_as_cli(cascade["branch"], main)
    assert_table_as_cli(cascade["switched"]["branch"], switched)
    side = json.loads(main.with_suffix(".json").read_text())
    assert [(s["kind"], s["parameter"]) for s in side["special_points"]] == [
        (s["kind"], s["parameter"]) for s in cascade["special_points"]
    ]


def test_bifurcation_diagram_equals_the_command_line(cli, tmp_path):
    d = rc.bifurcation_diagram([0.08, 0.12115], strobe_points=50, transient_periods=100)
    out = tmp_path / "d.csv"
    cli("bifurcation", "--values", "0.08:0.12115:2", "--strobe-points", 50, "--transient-periods", 100,
        "--out", out)
    escaped = d.pop("escaped_values")
    assert_table_as_cli(d, out)
    assert escaped == json.loads(out.with_suffix(".json").read_text())["escaped_values"]


def test_bifurcation_diagram_one_point_on_a_period_one_orbit_and_hysteresis_free_there():
    d = rc.bifurcation_diagram([0.05], strobe_points=20, transient_periods=300, as_frame=True)
    assert len(d) == 40 and d.attrs["escaped_values"] == {"up": 0, "down": 0}
    y = d["y [a units]"]
    assert np.ptp(y) < 1e-6  # one point: the period-1 orbit (the transient decays slowly)
    assert d["direction"].tolist() == ["up"] * 20 + ["down"] * 20


def test_spectrum_equals_the_command_line_and_sums_to_the_damping(cli, tmp_path):
    s = rc.simulate(1.5, 0.08, duration=300.0, transient=100.0, spectrum=True)["lyapunov_spectrum"]
    out = tmp_path / "s.csv"
    cli("simulate", "--omega", 1.5, "--a", 0.08, "--duration", 300, "--transient", 100, "--spectrum",
        "--out", out)
    side = json.loads(out.with_suffix(".json").read_text())["lyapunov_spectrum"]
    assert s["exponents"] == side["exponents"]
    assert s["kaplan_yorke_dimension"] == side["kaplan_yorke_dimension"]
    assert s["exponents"] == sorted(s["exponents"], reverse=True)


def test_spectrum_sum_is_the_helmholtz_damping():
    # x'' + beta x' + x - x^2 = a sin(omega t): the phase-space volume contracts at -beta
    s = rc.simulate(0.8, 0.05, model="helmholtz", beta=0.1, duration=500.0, transient=50.0,
                    spectrum=True)["lyapunov_spectrum"]
    assert abs(s["sum"] + 0.1) < 1e-6
    assert rc.simulate(1.5, 0.3, duration=200.0, spectrum=True)["lyapunov_spectrum"] is None


def test_embedding_equals_the_command_lines_choice(cli, tmp_path):
    t = 0.05 * np.arange(4000)
    x = np.sin(t) + 0.5 * np.sin(2.3 * t)
    path = tmp_path / "x.csv"
    path.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    theirs = json.loads(cli("rqa", path, "--column", 1, "--dim", "auto", "--delay", "auto",
                            "--rr", 0.05))
    ours = rc.rqa(x, dim="auto", delay="auto", rr=0.05)
    e = ours["embedding"]
    for key in ("dim", "delay", "mutual_information", "autocorrelation", "false_neighbours"):
        assert np.asarray(e[key]).tolist() == theirs["embedding"][key], key
    assert ours["DET"] == theirs["measures"]["DET"]


def test_embedding_of_a_given_delay_chooses_only_the_dimension():
    t = 0.05 * np.arange(4000)
    e = rc.embedding(np.sin(t), delay=31)
    assert e["delay"] == 31 and "mutual_information" not in e and e["dim"] == 2


@pytest.mark.parametrize("call, kind, words", [
    (lambda: rc.continuation(0.01, 0.01, model="helmholtz", omega=0.8), ValueError, "the range is empty"),
    (lambda: rc.continuation(0.01, 0.1, a=0.1), ValueError, "a=0.1: the amplitude is the varied parameter"),
    (lambda: rc.continuation(0.01, 0.1, switch_index=2), ValueError, "switch_index=2: an option of switch="),
    (lambda: rc.continuation(0.01, 0.1, switch="fold"), ValueError, "switch='fold'"),
    (lambda: rc.continuation(0.01, 0.1, ds=0.1, ds_max=0.01), ValueError, "ds=0.1: is larger than ds_max"),
    (lambda: rc.continuation(0.01, 0.1, segments=0), ValueError, "segments=0: must be between 1 and 256"),
    (lambda: rc.continuation(-0.1, 0.5, parameter="omega"), ValueError, "start=-0.1: a frequency must be finite and > 0"),
    (lambda: rc.continuation(0.3, 0.4, omega=1.5), RuntimeError, "start=0.3: the first guess"),
    (lambda: rc.continuation(0.01, 0.05, model="helmholtz", omega=0.8, switch="branch-point"),
     RuntimeError, "the branch has 0 branch-point point(s)"),
    (lambda: rc.bifurcation_diagram([]), ValueError, "at least one parameter value"),
    (lambda: rc.bifurcation_diagram([0.1], steps_per_period=2), ValueError, "steps_per_period=2"),
    (lambda: rc.bifurcation_diagram(np.linspace(0, 0.1, 10**6), strobe_points=1000), MemoryError,
     "more than max_bytes"),
    (lambda: rc.simulate(1.5, 0.08, solver="rk4", spectrum=True), ValueError, "spectrum=True"),
    (lambda: rc.embedding(np.zeros((3, 2))), ValueError, "1-D series"),
    (lambda: rc.embedding([1.0, 2.0], dim=0), ValueError, "dim=0: must be >= 1"),
    (lambda: rc.embedding([1.0, 2.0], delay="best"), ValueError, "delay='best'"),
])
def test_refusals(call, kind, words):
    with pytest.raises(kind, match=__import__("re").escape(words)) as e:
        call()
    assert isinstance(e.value, rc.errors.RoadchaosError)


def test_every_error_class_is_the_builtin_one_too():
    e = rc.errors
    assert issubclass(e.InvalidArgument, ValueError) and issubclass(e.InvalidType, TypeError)
    assert issubclass(e.TooMuchMemory, MemoryError) and issubclass(e.ComputationFailed, RuntimeError)
    with pytest.raises(e.InvalidType, match="unexpected keyword argument 'epsilon'"):
        rc.rqa([1.0, 2.0, 3.0], eps=1.0, epsilon=2)


def test_a_bifurcation_curve_meets_the_branches_at_other_frequencies():
    c = rc.bifurcation_curve("period-doubling", 0.01, 0.11, (0.7, 0.9), omega=0.8, model="helmholtz")
    curve = c["curve"]
    w, a = curve["omega [rad/time]"], curve["a [forcing amplitude]"]
    assert c["seed"]["kind"] == "period-doubling" and abs(c["seed"]["a"] - 0.0808) < 1e-4
    assert w.min() >= 0.7 and w.max() <= 0.9 and len(w) > 10
    np.testing.assert_allclose(curve["critical_multiplier_modulus [1]"], 1.0, atol=1e-8)
    np.testing.assert_allclose(curve["critical_multiplier_angle [rad]"], np.pi, atol=1e-6)
    # an independent check: the branch in a from rest at the frequency of a point near the seed
    # (on the same, folded, resonance branch) doubles its period at that point's a
    near = [k for k in range(len(w)) if 0.005 < abs(w[k] - 0.8) < 0.03]
    assert len(near) >= 2
    for k in near[:2]:
        branch = rc.continuation(0.01, 0.13, model="helmholtz", omega=float(w[k]))
        pd = [s["parameter"] for s in branch["special_points"] if s["kind"] == "period-doubling"]
        assert min(abs(p - a[k]) for p in pd) < 1e-8, (w[k], a[k], pd)


@pytest.mark.parametrize("call, kind, words", [
    (lambda: rc.bifurcation_curve("cusp", 0.01, 0.1, (0.7, 0.9)), ValueError, "kind='cusp'"),
    (lambda: rc.bifurcation_curve("fold", 0.01, 0.1, (0.9, 0.7), omega=0.8), ValueError, "omega_range=(0.9, 0.7)"),
    (lambda: rc.bifurcation_curve("fold", 0.01, 0.1, (1.0, 2.0), omega=0.8), ValueError, "hold omega=0.8"),
    (lambda: rc.bifurcation_curve("branch-point", 0.01, 0.05, (0.7, 0.9), omega=0.8, model="helmholtz"),
     RuntimeError, "has 0 branch-point point(s)"),
])
def test_bifurcation_curve_refusals(call, kind, words):
    with pytest.raises(kind, match=__import__("re").escape(words)):
        call()
