"""rqa_part and merge_rqa_parts: the merged parts equal the single run bit for bit (every
measure and histogram) in every profile, for auto and cross recurrence, in any order; the
parts are compact; a part missing, twice, damaged or of another analysis is refused."""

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
    edited = bytearray(texts[0])
    edited[-40] ^= 1
    for given, words in [
        (texts[:2], "part 2 of 3 is missing"),
        (texts + texts[:1], "twice"),
        (texts[:2] + [other], "part 2 belongs to another analysis"),
        ([bytes(edited)] + texts[1:], "does not match its digest"),
        ([texts[0][:-1]] + texts[1:], "does not match its digest"),
        ([b"not a part"] + texts[1:], "not a part of roadchaos rqa"),
        ([], "at least one part"),
    ]:
        with pytest.raises(ValueError, match=words):
            rc.merge_rqa_parts(given)
    with pytest.raises(ValueError, match="part=3: parts are counted 0 to parts - 1 = 2"):
        rc.rqa_part(rossler, 3, 3, eps=1.0)
    with pytest.raises(ValueError, match="engine='dense': a split run is matrix-free"):
        rc.rqa_part(rossler, 0, 3, eps=1.0, engine="dense")


def test_parts_are_compact(rossler):
    """A few bytes per open segment: the 7 parts of 1200 points in about 10 kB."""
    parts = [rc.rqa_part(rossler, i, 7, dim=3, delay=6, eps=1.2) for i in range(7)]
    assert all(p.startswith(b"roadchaos-rqa-part 4\n") for p in parts)
    assert sum(len(p) for p in parts) < 20_000, sum(len(p) for p in parts)
