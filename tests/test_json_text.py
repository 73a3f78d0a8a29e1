"""``json_contract.dumps`` writes what ``json.dumps(document, indent=1)`` writes,
character for character (issue 20: the standard library's indented encoder is
Python, one generator step per token)."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction

import symnurbs
from symnurbs.io.json_contract import curve_to_dict, dumps


def test_documents_of_every_kind_are_written_as_json_writes_them():
    points = [(Fraction(i), Fraction((7 * i * i) % 13, 3)) for i in range(9)]
    for param, knots, weights, irrational in [("uniform", "uniform", "centroid", True), ("chord", "average", "unit", True),
                                              ("centripetal", "centroid", "centroid", False)]:
        document = curve_to_dict(symnurbs.interpolate(points, 3, param, knots, weights), 15, irrational=irrational,
                                 warnings=["a warning with \"quotes\", ü and a\nnewline"])
        assert dumps(document) == json.dumps(document, indent=1)
    odd = {"empty": [], "nothing": {}, "flags": [True, False, None], "n": [0, -7, 10**30], "x": [1.5, -0.0, 1e300],
           "flagged": {"exact": None, "decimal": "0.000", "zero_not_proven": True, "abs_bound": "1e-200"},
           "nested": [[[{"exact": "1/3", "decimal": "0.333"}]], ({"k": "ä\t"},)], "keys": {1: "int key"}}
    assert dumps(odd) == json.dumps(odd, indent=1)


def test_the_command_writes_the_same_json(tmp_path):
    data = tmp_path / "points.csv"
    data.write_text("".join(f"{i},{(7 * i * i) % 13}/3\n" for i in range(30)))
    done = subprocess.run([sys.executable, "-m", "symnurbs", "interpolate", str(data), "--param", "chord", "--knots",
                           "average", "--format", "json", "--quiet"], capture_output=True, text=True, check=True)
    assert done.stdout == json.dumps(json.loads(done.stdout), indent=1) + "\n"
