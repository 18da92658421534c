"""rqa_part and merge_rqa_parts: the merged parts equal the single run bit for bit (every
measure and histogram) in every profile, for auto and cross recurrence, in any order; a part
missing, twice, damaged or of another analysis is refused."""

import json

import numpy as np
import pytest

import roadchaos as rc


def same(a, b):
    assert all(a[k] == b[k] for k in rc.MEASURES), [k for k in rc.MEASURES if a[k] != b[k]]
    for k in ("diagonal", "vertical", "white"):
        np.testing.assert_array_equal(a["histograms"][k], b["histograms"][k])
    assert (a["recurrences"], a["cells"], a["epsilon"]) == (b["recurrences"], b["cells"], b["epsilon"])


@pytest.mark.parametrize("profile", rc.PROFILES)
@pytest.mark.parametrize("parts", [1, 3, 7])
def test_merged_parts_are_the_single_run(rossler, profile, parts):
    options = dict(dim=3, delay=6, eps=1.2, profile=profile)
    texts = [rc.rqa_part(rossler, i, parts, **options) for i in range(parts)]
    same(rc.merge_rqa_parts(texts[::-1]), rc.rqa(rossler, **options))


def test_merged_cross_parts_are_the_single_cross_run(rossler, noise):
    options = dict(dim=2, delay=4, rr=0.08, theiler=0)
    texts = [rc.rqa_part(rossler, i, 5, y=noise[:700], **options) for i in range(5)]
    same(rc.merge_rqa_parts(texts), rc.cross_rqa(rossler, noise[:700], **options))


def test_bad_parts_are_refused(rossler):
    texts = [rc.rqa_part(rossler, i, 3, dim=2, delay=3, eps=1.0) for i in range(3)]
    other = rc.rqa_part(rossler, 2, 3, dim=2, delay=3, eps=0.9)
    damaged = json.loads(texts[0])
    damaged["part"]["rows"] = "many"
    for given, words in [
        (texts[:2], "part 2 of 3 is missing"),
        (texts + texts[:1], "twice"),
        (texts[:2] + [other], "part 2 belongs to another analysis"),
        ([json.dumps(damaged)] + texts[1:], "a damaged part"),
        (["not json"] + texts[1:], "not a part's text"),
    ]:
        with pytest.raises(ValueError, match=words):
            rc.merge_rqa_parts(given)
    with pytest.raises(ValueError, match="part=3: parts are counted 0 to parts - 1 = 2"):
        rc.rqa_part(rossler, 3, 3, eps=1.0)
    with pytest.raises(ValueError, match="engine='dense': a split run is matrix-free"):
        rc.rqa_part(rossler, 0, 3, eps=1.0, engine="dense")
