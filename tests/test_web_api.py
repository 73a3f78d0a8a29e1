"""The explorer's JSON hooks against the command line they promise to equal:
``/api/curve`` is ``symnurbs interpolate --format json`` byte for byte (thesis data,
random data, exact strings and JSON numbers), ``/api/explain`` and ``/api/compare``
likewise; every bad input is a 400 with the library's error class and message (or a
413 for a body too large), never a 500; a computation over its budget is stopped and
the server keeps answering; a newer request from the same tab ends the older one."""

from __future__ import annotations

import asyncio
import io
import json
import os
import random
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

try:
    from starlette.testclient import TestClient
except ImportError:  # a failure under CI, a stated skip elsewhere
    if os.environ.get("CI") == "true":
        raise
    pytest.skip("the web extra is not installed (pip install 'symnurbs[web]' httpx); CI never skips this",
                allow_module_level=True)

from symnurbs.cli import main  # noqa: E402
from symnurbs.construction import thesis  # noqa: E402
from symnurbs.web.app import create_app  # noqa: E402
from symnurbs.web.requests import MAX_BODY_BYTES, MAX_POINTS  # noqa: E402
from symnurbs.web.workers import Overtime, Superseded, WorkerPool  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
THESIS_BODY = {"points": [[str(c) for c in q] for q in thesis.POINTS]}


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(allowed_hosts=None, budget=120)) as c:
        yield c


def cli(argv: list[str]) -> str:
    out = io.StringIO()
    with redirect_stdout(out):
        assert main(argv) == 0
    return out.getvalue()


def write_csv(tmp_path, points) -> str:
    path = tmp_path / "points.csv"
    path.write_text("\n".join(",".join(str(c) for c in q) for q in points) + "\n")
    return str(path)


def test_thesis_curve_equals_the_command_line_byte_for_byte(client):
    printed = subprocess.run([sys.executable, "-m", "symnurbs", "interpolate", "thesis", "--format", "json"],
                             capture_output=True, check=True, cwd=ROOT).stdout
    r = client.post("/api/curve", json={**THESIS_BODY, "degree": 3, "parametrization": "uniform", "knots": "uniform",
                                        "weights": "centroid"}, headers={"X-Symnurbs-Request": "tab:7"})
    assert r.status_code == 200
    assert r.content == printed
    assert r.headers["X-Symnurbs-Request"] == "tab:7"
    # the defaults are the command line's
    assert client.post("/api/curve", json=THESIS_BODY).content == printed


@pytest.mark.parametrize("seed", range(4))
def test_random_data_equal_the_command_line(client, tmp_path, seed):
    rng = random.Random(seed)
    n = rng.randint(4, 9)
    dim = rng.choice([2, 3])
    points = [[str(i * 2 + rng.randint(0, 1))] + [f"{rng.randint(-40, 40)}/{rng.randint(1, 7)}" for _ in range(dim - 1)]
              for i in range(n)]
    degree = rng.randint(1, min(4, n - 1))
    param = rng.choice(["uniform", "chord", "centripetal"])
    knots = rng.choice(["uniform", "average"])
    weights = rng.choice(["centroid", "unit"])
    printed = cli(["interpolate", write_csv(tmp_path, points), "--degree", str(degree), "--param", param,
                   "--knots", knots, "--weights", weights, "--format", "json"])
    r = client.post("/api/curve", json={"points": points, "degree": degree, "parametrization": param, "knots": knots,
                                        "weights": weights})
    assert r.status_code == 200, r.text
    assert r.text == printed


def test_json_numbers_are_read_by_their_decimal_text(client, tmp_path):
    body = '{"points": [[0, 0], [1, 0.1], [2, 3.25], [3, 1e-1], [4, 0]], "degree": 2}'
    printed = cli(["interpolate", write_csv(tmp_path, [[0, 0], [1, "0.1"], [2, "3.25"], [3, "1e-1"], [4, 0]]),
                   "--degree", "2", "--format", "json"])
    r = client.post("/api/curve", content=body, headers={"Content-Type": "application/json"})
    assert r.text == printed
    assert json.loads(r.text)["points"][1][1]["exact"] == "1/10"


def test_explicit_weights_and_knots(client):
    body = {"points": [["0", "0"], ["1", "2"], ["3", "2"], ["4", "0"]], "degree": 2, "weights": ["1", "2", "1/2", "1"],
            "knots": ["0", "0", "0", "1/3", "1", "1", "1"]}
    d = client.post("/api/curve", json=body).json()
    assert [w["exact"] for w in d["weights"]] == ["1", "2", "1/2", "1"]
    assert [u["exact"] for u in d["knots"]] == ["0", "0", "0", "1/3", "1", "1", "1"]


def test_explain_equals_the_command_line(client, tmp_path):
    points = [["1", "2"], ["3", "2"], ["5", "7/2"], ["4", "5"], ["7", "5"]]
    printed = cli(["explain", "P[2].y", "--data", write_csv(tmp_path, points), "--degree", "2", "--format", "json"])
    r = client.post("/api/explain", json={"points": points, "degree": 2, "id": "P[2].y"})
    assert r.status_code == 200
    assert r.text == printed


def test_compare_equals_the_command_line(client, tmp_path):
    points = [["0", "0"], ["1", "1"], ["2", "0"], ["3", "1"], ["4", "0"]]
    printed = json.loads(cli(["compare", write_csv(tmp_path, points), "--degree", "2", "--weights", "unit",
                              "--format", "json"]))
    answer = client.post("/api/compare", json={"points": points, "degree": 2, "weights": "unit"}).json()
    assert answer["data"].pop("source") == "the request body"
    printed["data"].pop("source")
    assert answer == printed


def test_compare_in_parts_is_the_same_bytes(client, tmp_path):
    """The server measures the nine methods in parts on its two workers and joins
    them: the bytes of the one-process job, and the command line's document."""
    from symnurbs.web.jobs import compare_job

    points = [["0", "0"], ["1", "2"], ["3", "5/2"], ["4", "0"], ["6", "1"]]
    body = {"points": points, "degree": 2, "weights": "centroid"}
    r = client.post("/api/compare", json=body)
    assert r.status_code == 200
    assert r.content == compare_job({"points": points, "degree": 2, "weights": "centroid"})[1]
    printed = cli(["compare", write_csv(tmp_path, points), "--degree", "2", "--format", "json"])
    document = json.loads(printed)
    document["data"]["source"] = "the request body"
    assert r.text == json.dumps(document, indent=1, ensure_ascii=False) + "\n"


def test_evaluate_and_panel_agree_with_the_library(client):
    import symnurbs
    from symnurbs.io import latex

    curve = symnurbs.interpolate(thesis.POINTS, 3)
    e = client.post("/api/evaluate", json={**THESIS_BODY, "u": "0.41"}).json()
    assert e["u"] == "41/100" and e["span"] == 2 and e["nonzero"] == [2, 3, 4, 5]
    assert [c["decimal"] for c in e["point"]] == [c.decimal(15) for c in curve("41/100")]
    at_knot = client.post("/api/evaluate", json={**THESIS_BODY, "u": "1/3"}).json()
    assert at_knot["span"] == 2 and at_knot["nonzero"] == [2, 3, 4]  # N_{5,3} starts as (u - 1/3)^3
    assert client.post("/api/evaluate", json={**THESIS_BODY, "u": "1"}).json()["nonzero"] == [8]
    p = client.post("/api/panel", json={**THESIS_BODY, "span": 2}).json()
    assert p["x"]["latex"] == latex.span_function(curve.coordinates()[2])
    assert [q["index"] for q in p["P"]] == [2, 3, 4, 5]  # the control points acting on [1/3, 1/2)
    assert p["P"][2]["latex"] == "P_{4} = " + latex.point(curve.control_points[4])
    assert p["H"]["check"][3] == "H[3] = 3/8"
    assert p["x"]["check"][0].startswith("x(u)@[1/3,1/2].u^0 = ")
    two = client.post("/api/panel", json={**THESIS_BODY, "span": 2, "digits": 2}).json()
    assert two["P"][0]["latex"] == "P_{2} = " + latex.point(curve.control_points[2], digits=2)


def test_downloads_are_the_writers_output(client):
    import symnurbs
    from symnurbs.io import latex
    from symnurbs.io.export.formats import export

    curve = symnurbs.interpolate(thesis.POINTS, 3)
    r = client.post("/api/download", json={**THESIS_BODY, "format": "latex"})
    assert r.status_code == 200 and r.text == latex.document(curve, digits=2)
    assert 'filename="curve.tex"' in r.headers["content-disposition"]
    r = client.post("/api/download", json={**THESIS_BODY, "format": "js"})
    assert r.text == export(curve, "js")


def test_sources_and_upload(client):
    names = [s["name"] for s in client.get("/api/sources").json()["sources"]]
    assert names[0] == "thesis" and "circle.csv" in names
    ok = client.post("/api/parse", json={"text": "x,y\n1,2\n7/2,3.25\n", "name": "a.csv"}).json()
    assert ok == {"points": [["1", "2"], ["7/2", "3.25"]], "columns": ["x", "y"]}
    bad = client.post("/api/parse", json={"text": "1,2\n3,abc\n", "name": "bad.csv"})
    assert bad.status_code == 400
    assert bad.json()["message"] == "line 2 of 'bad.csv': coordinate 1 of Q_1 must be a decimal or a fraction such " \
                                    "as 7/2, got 'abc'"


P4 = [["0", "0"], ["1", "1"], ["2", "0"], ["3", "1"]]

BAD = [
    ("{", "InputError", "broken JSON in the request body"),
    ("[1, 2]", "InputError", "the request body must be a JSON object, got an array"),
    ('{"points": "1,2"}', "InputError", "points must be an array of points"),
    ('{"points": [[1, 2], [3, true]]}', "InputError", "coordinate 1 of Q_1 must be a number or a string"),
    ('{"points": [[1, 2], [3, "x"]]}', "InputError", "coordinate 1 of Q_1 must be a decimal or a fraction such as 7/2, got 'x'"),
    ('{"points": [[1, 2], [3, NaN]]}', "InputError", "numbers must be finite, got NaN"),
    ('{"points": [[1, 2], [3, "1e100000"]], "degree": 1}', "InputError", "exponent 100000, beyond the limit"),
    ('{"points": [[1, 2], [3, 4]], "degree": 3}', "DegreeError", "degree 3 needs at least 4 points (p+1), got 2"),
    ('{"points": [[1, 2], [3, 4]], "degree": "1"}', "DegreeError", "degree must be a JSON integer, got the string '1'"),
    ('{"points": [[1, 2], [3, 4]], "degree": 1.5}', "DegreeError", "degree must be a JSON integer, got the number 1.5"),
    ('{"points": [[1, 2], [3, 4]], "degree": 99}', "DegreeError", "degree must be from 1 to 15"),
    ('{"points": [[0, 0], [1, 1], [1, 1], [2, 0]], "parametrization": "chord"}', "DegenerateDataError", "zero chord"),
    ('{"points": [[1, 1], [1, 1], [1, 1]], "degree": 1}', "DegenerateDataError", "all 3 points are equal"),
    ('{"points": [[0, 0], [1, 1], [2, 0], [3, 1]], "knots": "spline"}', "KnotVectorError",
     "knots must be one of uniform, average, centroid or a list of exact numbers, got 'spline'"),
    ('{"points": [[0, 0], [1, 1], [2, 0], [3, 1]], "parametrization": "arc"}', "MethodError",
     "parametrization must be one of uniform, chord, centripetal, got 'arc'"),
    ('{"points": [[0, 0], [1, 1], [2, 0], [3, 1]], "weights": ["1", "2"]}', "WeightError", ""),
    ('{"points": [[0, 0], [1, 1], [2, 0], [3, 1]], "colour": "red"}', "InputError", "unknown field 'colour'"),
    ('{"points": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], "degree": 2, "parametrization": "chord", "knots": "centroid"}',
     None, ""),
]


@pytest.mark.parametrize("body, kind, message", BAD)
def test_bad_input_is_a_400_with_the_librarys_error(client, body, kind, message):
    r = client.post("/api/curve", content=body, headers={"X-Symnurbs-Request": "r1"})
    if kind is None:  # valid data: either a curve or the library's Schoenberg-Whitney refusal, never a 500
        assert r.status_code == 200 or (r.status_code == 400 and r.json()["error"] == "SingularSystemError")
        return
    assert r.status_code == 400, r.text
    answer = r.json()
    assert answer["error"] == kind and message in answer["message"]
    assert "Traceback" not in r.text
    assert r.headers["X-Symnurbs-Request"] == "r1"


def test_error_names_the_control_that_caused_it(client):
    r = client.post("/api/curve", json={"points": P4, "degree": 7})
    assert r.json()["field"] == "degree"
    r = client.post("/api/curve", json={"points": P4, "weights": ["1", "0", "1", "1"]})
    assert r.status_code == 400 and r.json() == {"error": "WeightError", "field": "weights",
                                                 "message": r.json()["message"]}


def test_the_library_message_is_the_cli_message(client, tmp_path):
    path = write_csv(tmp_path, [[0, 0], [1, 1], [1, 1], [2, 0]])
    err = io.StringIO()
    with redirect_stderr(err):
        assert main(["interpolate", path, "--param", "chord"]) == 2
    err = err.getvalue()
    r = client.post("/api/curve", json={"points": [[0, 0], [1, 1], [1, 1], [2, 0]], "parametrization": "chord"})
    assert err.strip() == f"symnurbs: error: {r.json()['message']}"


def test_limits(client):
    too_many = {"points": [[str(i), "0"] for i in range(MAX_POINTS + 1)]}
    r = client.post("/api/curve", json=too_many)
    assert r.status_code == 400 and r.json()["message"] == f"{MAX_POINTS + 1} points are more than the limit of {MAX_POINTS}"
    r = client.post("/api/curve", content=b" " * (MAX_BODY_BYTES + 1))
    assert r.status_code == 413 and r.json()["error"] == "RequestTooLarge"
    r = client.post("/api/explain", json={**THESIS_BODY, "id": "nonsense"})
    assert r.status_code == 400 and r.json()["error"] == "QuantityError"
    assert client.get("/api/curve").status_code == 405
    assert client.get("/static/../app.py").status_code == 404


def test_the_page_and_assets_load_nothing_from_elsewhere(client):
    page = client.get("/")
    assert page.status_code == 200 and "default-src 'self'" in page.headers["content-security-policy"]
    assert "http" not in page.text.replace("http://www.w3.org", "")
    for asset in ["katex/katex.min.js", "katex/katex.min.css", "katex/fonts/KaTeX_Main-Regular.woff2", "explorer.js"]:
        assert client.get(f"/static/{asset}").status_code == 200


def test_a_foreign_host_header_is_refused():
    with TestClient(create_app(), base_url="http://evil.example") as c:
        assert c.get("/api/start").status_code == 400
    with TestClient(create_app(), base_url="http://127.0.0.1:8765") as c:
        assert c.get("/api/start").status_code == 200


def test_overtime_is_stopped_and_the_server_stays_responsive():
    with TestClient(create_app(allowed_hosts=None, budget=0.2, workers=1)) as c:
        r = c.post("/api/compare", json=THESIS_BODY)  # the nine methods take seconds
        assert r.status_code == 503 and r.json()["error"] == "Overtime"
        small = c.post("/api/curve", json={"points": P4, "degree": 1, "weights": "unit"})
        assert small.status_code == 200  # a fresh worker took the stopped one's place


def test_a_newer_job_of_the_same_key_ends_the_older_one():
    async def scenario():
        pool = WorkerPool(size=1, budget=120)
        await pool.start()
        try:
            slow = asyncio.ensure_future(pool.run("compare", {"points": THESIS_BODY["points"], "degree": 3,
                                                              "weights": "centroid"}, key="tab"))
            await asyncio.sleep(0.5)
            fast = await pool.run("thesis", {}, key="tab")
            with pytest.raises(Superseded):
                await slow
            other = await pool.run("curve", {"points": P4, "degree": 1, "parametrization": "uniform",
                                             "knots": "uniform", "weights": "unit"})
            return fast, other
        finally:
            await pool.stop()

    fast, other = asyncio.run(scenario())
    assert json.loads(fast[1])["points"][2] == ["5", "7/2"]
    assert json.loads(other[1])["degree"] == 1
    assert Overtime.__doc__


def test_preview_is_the_contracts_decimals(client):
    body = {"points": [["0", "0"], ["1", "2"], ["3", "5/2"], ["4", "0"], ["6", "1"]], "parametrization": "centripetal"}
    full = client.post("/api/curve", json=body).json()
    preview = client.post("/api/preview", json=body).json()
    decimals = lambda xs: [x["decimal"] for x in xs]  # noqa: E731
    assert preview["knots"] == decimals(full["knots"]) and preview["weights"] == decimals(full["weights"])
    assert preview["control_points"] == [decimals(p) for p in full["control_points"]]
    # no span coefficients: the page draws from these (geometry.js coordinatesOf, tested in the browser)
    assert set(preview) == {"degree", "dimension", "knots", "weights", "control_points"}
    assert preview["degree"] == full["degree"] == 3 and preview["dimension"] == 2


def test_a_new_curve_of_a_tab_ends_its_panel_but_not_another_tabs():
    """A drag's new curve (preview or exact) ends the same tab's panel and hover value
    computations, which are of the old curve (409); another tab's go on."""
    import httpx

    app = create_app(allowed_hosts=None, budget=120)
    fifty = {"points": [[str(i), str((i * 7) % 11)] for i in range(50)], "span": "20", "digits": None}

    async def scenario():
        async with app.router.lifespan_context(app):
            transport = httpx.ASGITransport(app=app)
            async with httpx.AsyncClient(transport=transport, base_url="http://127.0.0.1") as c:
                mine = asyncio.ensure_future(c.post("/api/panel", json=fifty, headers={"X-Symnurbs-Tab": "a"}))
                other = asyncio.ensure_future(c.post("/api/panel", json=fifty, headers={"X-Symnurbs-Tab": "b"}))
                await asyncio.sleep(0.3)
                preview = await c.post("/api/preview", json={"points": P4, "degree": 1},
                                       headers={"X-Symnurbs-Tab": "a"})
                return await mine, await other, preview

    mine, other, preview = asyncio.run(scenario())
    assert preview.status_code == 200
    assert mine.status_code == 409 and mine.json()["error"] == "Superseded"
    assert other.status_code == 200 and other.json()["span"] == 20
