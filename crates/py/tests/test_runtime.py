"""Long calls: the GIL is released (another Python thread runs during one), Ctrl-C stops them
within a moment (the engines check between tiles, columns and windows), and the thread count
is bounded by the argument."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import roadchaos as rc


def long_series(n):
    t = np.arange(n)
    return np.sin(0.05 * t) + 0.3 * np.cos(0.011 * t)


def test_the_gil_is_released_during_a_long_call():
    x = long_series(60_000)
    stamps = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.002)

    t = threading.Thread(target=tick)
    t.start()
    time.sleep(0.05)
    started = time.perf_counter()
    rc.rqa(x, dim=3, delay=4, eps=0.05, threads=1)
    ended = time.perf_counter()
    stop.set()
    t.join()
    # the other thread ran in the middle of the call: with the GIL held by the call it could
    # not have run there at all (only before the call took the GIL, or after it gave it back)
    margin = 0.1 * (ended - started)
    inside = [s for s in stamps if started + margin < s < ended - margin]
    assert ended - started > 0.05 and len(inside) >= 10, (ended - started, len(inside))


@pytest.mark.parametrize("threshold", [{"eps": 0.05}, {"rr": 0.05}])
def test_ctrl_c_interrupts_a_long_call(threshold):
    # N = 10^6: minutes on one thread; interrupted after 0.3 s it must stop at once
    x = long_series(1_000_000)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rc.rqa(x, dim=3, delay=4, threads=1, **threshold)
    elapsed = time.perf_counter() - started
    timer.join()
    assert elapsed < 10.0, elapsed
    # the module is usable afterwards
    assert rc.rqa(x[:500], eps=0.05)["RR"] > 0


def test_ctrl_c_interrupts_a_sweep():
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # 2000 x 64 points of 2000 time units: far longer than a few seconds
        rc.sweep(np.linspace(0.5, 2.5, 2000), np.linspace(0.01, 0.2, 64), time=2000.0, threads=1)
    timer.join()
    assert time.perf_counter() - started < 15.0


def test_threads_bound_the_pool():
    # rayon's pool of the call: a thread-local check through the result would need hooks, so
    # check what can be observed: any count gives the same bytes, and 0 is refused
    x = long_series(5000)
    a = rc.rqa(x, dim=2, delay=3, eps=0.1, threads=1)
    b = rc.rqa(x, dim=2, delay=3, eps=0.1, threads=4)
    assert {k: a[k] for k in rc.MEASURES} == {k: b[k] for k in rc.MEASURES}
    with pytest.raises(ValueError, match="threads=0"):
        rc.rqa(x, eps=0.1, threads=0)


@pytest.mark.parametrize("long_call", [
    # some 12 000 points of tiny steps, each a Newton correction by multiple shooting: minutes
    lambda: rc.continuation(0.005, 0.125, omega=1.5, ds=1e-5, ds_max=1e-5, max_points=100_000),
    # 80 000 drives: many minutes; Ctrl-C is looked at every 64 drives
    lambda: rc.escape_map([10.0, 20.0], classes=["C", "D"], seeds=20_000, length=200.0, threads=1),
    # 400 x 400 values of 300 periods each: minutes
    lambda: rc.bifurcation_diagram(np.linspace(0.01, 0.1, 400), strobe_points=400, threads=1),
    # 10^7 time units of DOP853 at 1e-10: hours
    lambda: rc.simulate(1.5, 0.08, duration=1e7, dt=1e5),
    # 10^6 points of noise in 3 dimensions: 5·10^11 pairs for each correlation sum, hours
    lambda: rc.invariants(np.random.default_rng(1).standard_normal(1_000_000), dim=3,
                          methods=["correlation"], threads=1),
], ids=["continuation", "escape_map", "bifurcation_diagram", "simulate", "invariants"])
def test_ctrl_c_interrupts_the_experiments(long_call):
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        long_call()
    timer.join()
    assert time.perf_counter() - started < 10.0


def test_the_package_offers_its_public_names_only():
    names = dir(rc)
    assert names == sorted(rc.__all__ + ["__version__"])
    for private in ("np", "Any", "Optional", "Union", "annotations"):
        assert private not in names
    for name in rc.__all__:
        assert getattr(rc, name) is not None, name
    from importlib.metadata import version

    assert rc.__version__ == version("roadchaos")


def test_every_function_has_a_numpy_docstring():
    functions = [getattr(rc, n) for n in rc.__all__ if callable(getattr(rc, n))]
    functions.append(rc.melnikov.critical)
    for f in functions:
        doc = f.__doc__ or ""
        for section in ("Parameters", "Returns", "Raises", "Examples", "References"):
            assert f"\n    {section}\n    {'-' * len(section)}\n" in doc, (f.__name__, section)
        assert "{" + "options}" not in doc and "{" + "model}" not in doc, f.__name__
