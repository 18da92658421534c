"""recurrence_network: closed forms of a ring lattice, pyunicorn's transitivity, and the
command line's network section and node table bit for bit."""

import json

import numpy as np
import pytest

import roadchaos as rc


def test_a_circle_is_a_ring_lattice_of_four_neighbours():
    # neighbours 2 sin(pi/200) = 0.031 and 0.063 apart are within eps, 0.094 is not: every node
    # has degree 4, transitivity 3 (k - 2) / (4 (k - 1)) = 1/2, diameter n / k = 50
    t = 2 * np.pi * np.arange(200) / 200
    n = rc.recurrence_network(np.column_stack([np.cos(t), np.sin(t)]), eps=0.07, paths=True)
    assert n["links"] == 400 and n["degree"].tolist() == [4] * 200
    assert n["transitivity"] == pytest.approx(0.5, abs=1e-15) and n["diameter"] == 50
    assert n["local_clustering"].tolist() == [0.5] * 200
    assert n["link_density"] == pytest.approx(400 / (200 * 199 / 2), rel=1e-15)
    # the ring of 200 nodes, 2 hops a step: the mean of ceil(d / 2) over the distances d
    d = np.minimum(np.arange(1, 200), 200 - np.arange(1, 200))
    assert n["average_path_length"] == pytest.approx(np.mean(np.ceil(d / 2)), rel=1e-12)


def test_recurrence_network_equals_the_command_line(rossler, cli, tmp_path):
    path = tmp_path / "x.csv"
    path.write_text("x\n" + "\n".join(repr(float(v)) for v in rossler[:600]) + "\n")
    nodes = tmp_path / "nodes.csv"
    out = json.loads(cli("rqa", path, "--column", 1, "--dim", 3, "--delay", 6, "--eps", 1.2,
                         "--network", "--network-paths", "--network-nodes", nodes))
    ours = rc.recurrence_network(rossler[:600], dim=3, delay=6, eps=1.2, paths=True)
    for key, value in out["network"].items():
        assert ours[key] == value, key
    import pandas as pd

    table = pd.read_csv(nodes)
    assert ours["degree"].tolist() == table["degree"].tolist()
    np.testing.assert_array_equal(ours["local_clustering"], table["local_clustering"].to_numpy())
    np.testing.assert_array_equal(ours["betweenness"], table["betweenness"].to_numpy())


def test_recurrence_network_refusals():
    with pytest.raises(MemoryError, match="max_bytes"):
        rc.recurrence_network(np.zeros(3000), eps=1.0, max_bytes=1000)
    with pytest.raises(TypeError, match="unexpected keyword argument 'path'"):
        rc.recurrence_network(np.zeros(30), eps=1.0, path=True)
