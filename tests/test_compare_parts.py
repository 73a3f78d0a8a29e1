"""The nine methods measured in parts and joined (symnurbs.quality.methods:
measure_methods, method_parts, joined_comparison), as the explorer's server does on
its two workers, give the document of ``symnurbs compare --format json`` byte for
byte, whatever the grouping."""

from __future__ import annotations

import json

import pytest

from symnurbs.quality.methods import comparison_to_dict, compare_methods, joined_comparison, measure_methods, method_parts

# degree 2 on five points: irrational chord and centripetal paths, centroid weights
POINTS = [["0", "0"], ["1", "2"], ["3", "5/2"], ["4", "0"], ["6", "1"]]
REPEATED = [["0", "0"], ["1", "1"], ["1", "1"], ["3", "0"], ["4", "2"]]  # zero chords: methods without a curve


def _dump(document) -> str:
    return json.dumps(document, indent=1, ensure_ascii=False)


@pytest.mark.parametrize("points, degree, weights", [(POINTS, 2, "centroid"), (POINTS, 2, "unit"),
                                                     (REPEATED, 2, "unit")])
def test_parts_joined_are_the_whole_comparison(points, degree, weights):
    whole = _dump(comparison_to_dict(compare_methods(points, degree, weights)))
    measured = {m.number: m for m in measure_methods(points, degree, weights)}
    for groups in ([[1, 3, 5, 7, 9], [2, 4, 6, 8]], [[9], [1, 2, 3, 4, 5, 6, 7, 8]]):
        parts = [part for g in groups for part in json.loads(json.dumps(method_parts([measured[n] for n in g])))]
        assert _dump(joined_comparison(points, degree, weights, parts)) == whole
    statuses = [m["status"] for m in json.loads(whole)["methods"]]
    assert ("ok" in statuses) and (weights != "unit" or points is not REPEATED or "degenerate" in statuses)


def test_a_changed_value_changes_the_ranks():
    """The join ranks by the values the parts carry, not by anything else."""
    measured = measure_methods(POINTS, 2, "unit")
    parts = json.loads(json.dumps(method_parts(measured)))
    before = joined_comparison(POINTS, 2, "unit", parts)["rankings"]["arc_length_excess"]
    worst = before[-1]
    best = next(p for p in parts if p["entry"]["number"] == before[0])
    next(p for p in parts if p["entry"]["number"] == worst)["values"]["arc_length_excess"] = \
        [str(x) for x in (0, 1, -1000, 1)]  # 2^-1000: smaller than every other
    after = joined_comparison(POINTS, 2, "unit", parts)["rankings"]["arc_length_excess"]
    assert after[0] == worst and after[1] == best["entry"]["number"]
