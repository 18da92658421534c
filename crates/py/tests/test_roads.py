"""ride and escape_map: against the command line on the same inputs (its tables column by
column, its ride numbers bit for bit), against their definitions, and their refusals."""

import json

import numpy as np
import pytest

import roadchaos as rc
from conftest import assert_table_as_cli


@pytest.fixture(scope="module")
def drive():
    return rc.ride(road_class="C", speed=20.0, length=200.0)


def test_ride_equals_the_command_line(drive, cli, tmp_path):
    summary = json.loads(cli("ride", "--out", tmp_path, "--class", "C", "--speed", 20, "--length", 200))
    assert drive["summary"] == summary
    assert_table_as_cli(drive["road"], tmp_path / "road.csv")
    assert_table_as_cli(drive["response"], tmp_path / "response.csv")


def test_ride_numbers_follow_from_the_response(drive):
    r, s = drive["response"], drive["summary"]
    body = r["body acceleration [m/s^2]"]
    assert s["body_acceleration_rms [m/s^2]"] == pytest.approx(np.sqrt(np.mean(body**2)), rel=1e-12)
    travel = r["suspension travel [m]"]
    assert s["suspension_travel_peak [m]"] == pytest.approx(np.max(np.abs(travel)), rel=1e-12)
    assert np.all(np.diff(r["time [s]"]) > 0) and r["distance [m]"][-1] == pytest.approx(
        20.0 * r["time [s]"][-1], rel=1e-12)


def test_escape_map_equals_the_command_line(cli, tmp_path):
    m = rc.escape_map([10.0, 20.0], classes=["H", "A"], seeds=4, length=100.0)
    cli("escape-map", "--out", tmp_path, "--classes", "A,H", "--speed", "10:20:2", "--seeds", 4,
        "--length", 100)
    assert_table_as_cli(m, tmp_path / "tile-0000-of-0001.csv")


def test_escape_map_never_on_a_smooth_road_always_on_the_roughest():
    m = rc.escape_map([20.0], reference_psd=[1e-6, 0.5], seeds=5, length=100.0, as_frame=True)
    assert m["escaped"].tolist() == [0, 5] and m["drives"].tolist() == [5, 5]
    assert m["escape probability [1]"].tolist() == [0.0, 1.0]


@pytest.mark.parametrize("call, kind, words", [
    (lambda: rc.ride(), ValueError, "give road_class= or reference_psd="),
    (lambda: rc.ride(road_class="Z"), ValueError, "road_class='Z'"),
    (lambda: rc.ride(road_class="C", reference_psd=1e-4), ValueError, "not both"),
    (lambda: rc.ride(road_class="C", speed=-1.0), ValueError, "speed"),
    (lambda: rc.ride(road_class="C", sampling_rate=10.0), ValueError, "sampling"),
    (lambda: rc.ride(road_class="C", length=1e6, speed=1.0), MemoryError, "more than max_bytes"),
    (lambda: rc.ride(road_class="C", length=1e9), ValueError, "length=1000000000.0: the road needs"),
    (lambda: rc.ride(road_class="C", band=(2.0, 1.0)), ValueError, "band=(2.0, 1.0)"),
    (lambda: rc.ride(road_class="C", method="fractal"), ValueError, "method='fractal'"),
    (lambda: rc.escape_map([20.0, 10.0], classes=["A"]), ValueError, "speeds must be > 0 and increase"),
    (lambda: rc.escape_map([20.0], classes=["A", "A"]), ValueError, "a class twice"),
    (lambda: rc.escape_map([20.0], reference_psd=[1e-3, 1e-4]), ValueError, "the values must increase"),
    (lambda: rc.escape_map([20.0], classes=["A"], seeds=0), ValueError, "seeds=0"),
    (lambda: rc.escape_map([20.0]), ValueError, "give classes= or reference_psd="),
])
def test_refusals(call, kind, words):
    with pytest.raises(kind, match=__import__("re").escape(words)) as e:
        call()
    assert isinstance(e.value, rc.errors.RoadchaosError)
