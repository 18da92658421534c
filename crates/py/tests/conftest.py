"""Shared series for the tests: the Rössler benchmark of the repository's comparisons, a
quarter-car trajectory (the paper's point '2'), white noise and an AR(1) process."""

import numpy as np
import pytest


def rossler_x(n, dt=0.05, sub=10, transient=100.0):
    """x of the Rössler system (a = b = 0.25, c = 4), RK4 with dt / sub, every dt, as
    benches/compare/compare_rqa.py makes it; float32-representable (pyunicorn computes in
    float32, so every tool sees the same data)."""
    a, b, c = 0.25, 0.25, 4.0

    def f(s):
        x, y, z = s
        return np.array([-y - z, x + a * y, b + z * (x - c)])

    s = np.array([1.0, 1.0, 0.0])
    h = dt / sub
    out = np.empty(n)
    skip = int(round(transient / dt))
    for k in range(skip + n):
        for _ in range(sub):
            k1 = f(s)
            k2 = f(s + 0.5 * h * k1)
            k3 = f(s + 0.5 * h * k2)
            k4 = f(s + h * k3)
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if k >= skip:
            out[k - skip] = s[0]
    return out.astype(np.float32).astype(np.float64)


@pytest.fixture(scope="session")
def rossler():
    return rossler_x(1200)


@pytest.fixture(scope="session")
def quarter_car():
    """y of the quarter car at the paper's point '2' (omega = 1.5, a = 0.12115), every 5th
    sample of the delta t = 0.00418 grid after a transient of 200, float32-representable."""
    import roadchaos as rc

    run = rc.simulate(1.5, 0.12115, transient=200.0, duration=40.0)
    y = run["y [a units]"][::5]
    return y.astype(np.float32).astype(np.float64)


@pytest.fixture(scope="session")
def noise():
    return np.random.default_rng(7).standard_normal(900).astype(np.float32).astype(np.float64)


@pytest.fixture(scope="session")
def ar1():
    rng = np.random.default_rng(11)
    x = np.empty(1000)
    x[0] = 0.0
    for i in range(1, len(x)):
        x[i] = 0.9 * x[i - 1] + rng.standard_normal()
    return x.astype(np.float32).astype(np.float64)


@pytest.fixture(scope="session")
def cli():
    """Runs the command line ``roadchaos`` (``ROADCHAOS_CLI``: its path; .ci/run sets it to the
    binary its tests built) and returns its stdout; skips where it is not set."""
    import os
    import subprocess

    path = os.environ.get("ROADCHAOS_CLI")
    if not path:
        pytest.skip("ROADCHAOS_CLI is not set: the comparison with the command line needs its binary")

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return done.stdout

    return run


def as_written(values):
    """Numbers as the command line's CSV writes them (``{:.10e}``, read back), NaN kept."""
    return np.array([float(f"{v:.10e}") for v in np.asarray(values, dtype=float)])


def assert_table_as_cli(columns, path):
    """A dict of columns equals the command line's CSV at ``path``: the same headers in the same
    order, the same labels and integers, every number as the file writes it; and
    ``pandas.DataFrame`` of it has the dtypes of ``pandas.read_csv`` of the file."""
    import pandas as pd

    written = pd.read_csv(path)
    assert list(columns) == list(written.columns)
    frame = pd.DataFrame(columns)
    for name in written.columns:
        ours, theirs = frame[name], written[name]
        assert ours.dtype == theirs.dtype, (name, ours.dtype, theirs.dtype)
        if theirs.dtype == np.float64:
            np.testing.assert_array_equal(as_written(ours), theirs.to_numpy(), err_msg=name)
        else:
            assert ours.tolist() == theirs.tolist(), name
