"""The explorer in a real headless Chromium (Selenium, chromedriver), against a real
``symnurbs serve``: points dragged with real pointer events (mouse and touch), typed,
added and removed; every option toggled; a bad CSV uploaded; and what the page shows
(control points, formulas, values under the cursor) compared with the library's own
values for the same data.  No request may leave the server's own origin.  Screenshots
go to $SYMNURBS_SCREENSHOTS (default: symnurbs-screenshots in the temp directory)."""

from __future__ import annotations

import pytest
import sympy

from web_browser import (browser_or_skip, requested_urls, screenshot, settle, start_browser, start_server, stop_server,
                         wait_for)

import symnurbs
from symnurbs.construction import thesis
from symnurbs.io import latex
from symnurbs.io.data_files import parse_table
from symnurbs.io.json_contract import curve_to_dict

THESIS = [[str(c) for c in q] for q in thesis.POINTS]


@pytest.fixture(scope="module")
def session():
    webdriver = browser_or_skip()
    process, url = start_server()
    driver = start_browser(webdriver)
    urls = []
    try:
        driver.get(url)
        settle(driver)
        yield driver, url, urls
        urls += requested_urls(driver)
    finally:
        driver.quit()
        status, out, err = stop_server(process)
    assert status == 0 and "symnurbs explorer stopped" in out and "Traceback" not in err  # Ctrl-C stops it cleanly
    network = [u for u in urls if not u.startswith(("data:", "blob:", "chrome:", "about:", "devtools:", "file:"))]
    foreign = [u for u in network if not u.startswith(url)]
    assert network and not foreign, foreign


def curve_of(input_):
    return symnurbs.interpolate(input_["points"], input_["degree"], parametrization=input_["parametrization"],
                                knots=input_["knots"], weights=input_["weights"])


def reset(driver, **input_):
    body = {"points": THESIS, "degree": 3, "parametrization": "uniform", "knots": "uniform", "weights": "centroid",
            **input_}
    driver.execute_script("window.symnurbs.setInput(arguments[0])", body)
    return settle(driver)


def shown_points(driver, selector: str):
    return driver.execute_script(
        f"return [...document.querySelector('svg.view').querySelectorAll('{selector}')].map(e => e.tagName === 'circle'"
        " ? [+e.getAttribute('cx'), +e.getAttribute('cy')] : [+e.getAttribute('x') + 3, +e.getAttribute('y') + 3])")


def assert_screen_matches_library(driver, state):
    """The state's result is the library's JSON; the drawn control points sit where the
    library's decimals put them (the map from data to pixels fitted on two data points);
    the exact panel shows the library's LaTeX."""
    curve = curve_of(state["input"])
    assert state["result"] == curve_to_dict(curve, 15)
    data = shown_points(driver, ".data-point")
    controls = shown_points(driver, ".control-point")
    qs = [[float(symnurbs.Real.from_expr(c).decimal(17)) for c in q] for q in curve.points]
    i, j = 0, max(range(len(qs)), key=lambda k: abs(qs[k][0] - qs[0][0]) + abs(qs[k][1] - qs[0][1]))
    scale = (data[j][0] - data[i][0]) / (qs[j][0] - qs[i][0]) if qs[j][0] != qs[i][0] else \
        -(data[j][1] - data[i][1]) / (qs[j][1] - qs[i][1])
    for k, p in enumerate(curve.control_points):
        x, y = (float(c.decimal(17)) for c in p[:2])
        expected = (data[i][0] + (x - qs[i][0]) * scale, data[i][1] - (y - qs[i][1]) * scale)
        assert abs(controls[k][0] - expected[0]) < 0.5 and abs(controls[k][1] - expected[1]) < 0.5, (k, controls[k], expected)
    span = driver.execute_script("return +document.getElementById('exact-span').textContent.match(/span (\\d+)/)[1]")
    shown = driver.execute_script("return Object.fromEntries([...document.querySelectorAll('.quantity')]"
                                  ".map(q => [q.dataset.quantity, q.querySelector('.math').dataset.latex]))")
    assert shown["x(u)"] == latex.span_function(curve.coordinates()[span], digits=6)
    controls = [k for k in range(len(curve.control_points)) if f"P{k}" in shown]
    assert len(controls) == curve.degree + 1  # the P_i acting on the span
    for k in controls:
        assert shown[f"P{k}"] == f"P_{{{k}}} = " + latex.point(curve.control_points[k], digits=6)
    assert shown["U"] == latex.knot_vector(curve, digits=6)
    # KaTeX typeset them: real glyphs, not the source text
    assert driver.execute_script("return document.querySelectorAll('.quantity .katex-html').length") == len(shown)


def test_loads_the_thesis_data(session):
    driver, _, _ = session
    state = settle(driver)
    assert state["input"] == {"points": THESIS, "degree": 3, "parametrization": "uniform", "knots": "uniform",
                              "weights": "centroid"}
    assert_screen_matches_library(driver, state)
    assert driver.execute_script("return document.querySelectorAll('[data-point-index]').length") == 9
    screenshot(driver, "01-thesis")


def test_drag_a_point_with_the_mouse(session):
    from selenium.webdriver import ActionChains

    driver, _, _ = session
    reset(driver)
    point = driver.find_element("css selector", 'svg.view [data-point-index="4"]')
    ActionChains(driver).move_to_element(point).click_and_hold().move_by_offset(15, 10).move_by_offset(25, 30) \
        .release().perform()
    state = settle(driver)
    moved = state["input"]["points"][4]
    assert moved != THESIS[4] and state["input"]["points"][:4] == THESIS[:4]
    assert float(moved[0]) > 7 and float(moved[1]) < 5  # right and down on the screen
    assert_screen_matches_library(driver, state)
    screenshot(driver, "02-dragged")


def test_drag_a_point_by_touch(session):
    from selenium.webdriver.common.actions import interaction
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.actions.pointer_input import PointerInput

    driver, _, _ = session
    reset(driver)
    point = driver.find_element("css selector", 'svg.view [data-point-index="2"]')
    actions = ActionBuilder(driver, mouse=PointerInput(interaction.POINTER_TOUCH, "finger"))
    actions.pointer_action.move_to(point).pointer_down().move_by(0, -20).move_by(0, -20).pointer_up()
    actions.perform()
    state = settle(driver)
    assert float(state["input"]["points"][2][1]) > 3.5 and state["input"]["points"][2][0] != "x"
    assert_screen_matches_library(driver, state)


def test_type_exact_numbers_add_and_remove(session):
    from selenium.webdriver import ActionChains, Keys

    driver, _, _ = session
    reset(driver)
    for box, text in [("q-0-0", "7/2"), ("q-1-1", "3.25")]:
        field = driver.find_element("id", box)
        field.clear()
        field.send_keys(text, Keys.TAB)  # a change event, as a user's
        settle(driver)
    state = settle(driver)
    assert state["input"]["points"][0] == ["7/2", "2"] and state["result"]["points"][0][0]["exact"] == "7/2"
    assert state["result"]["points"][1][1]["exact"] == "13/4"
    assert_screen_matches_library(driver, state)
    svg = driver.find_element("css selector", "svg.view")
    ActionChains(driver).move_to_element_with_offset(svg, 0, svg.size["height"] // 2 - 20).click().perform()
    state = settle(driver)
    assert len(state["input"]["points"]) == 10
    assert_screen_matches_library(driver, state)
    ActionChains(driver).double_click(driver.find_element("css selector", 'svg.view [data-point-index="9"]')).perform()
    driver.find_element("css selector", 'button.remove[data-i="0"]').click()
    state = settle(driver)
    assert state["input"]["points"] == [["3", "3.25"]] + THESIS[2:]


def test_every_option(session):
    from selenium.webdriver import Keys
    from selenium.webdriver.support.ui import Select

    driver, _, _ = session
    reset(driver)
    count = lambda selector: driver.execute_script(f"return document.querySelectorAll('{selector}').length")  # noqa: E731
    assert count("svg.view .control-polygon") == 1 and count("svg.view .knot-mark") == 7
    driver.find_element("id", "show-polygon").click()
    driver.find_element("id", "show-knots").click()
    driver.find_element("id", "show-comb").click()
    assert count("svg.view .control-polygon") == 0 and count("svg.view .knot-mark") == 0 and count("svg.view .comb") > 100
    for value, expected in [("1", 11), ("0", 12), ("3", 9)]:
        Select(driver.find_element("id", "basis-k")).select_by_value(value)
        assert count("#basis .basis-function") == expected  # m - k functions N_{i,k}
    assert count("#rational .rational-function") == 9
    screenshot(driver, "03-comb")
    for toggle in ("show-polygon", "show-knots", "show-comb"):
        driver.find_element("id", toggle).click()
    for control, value in [("parametrization", "chord"), ("knots", "average"), ("weights", "unit"),
                           ("parametrization", "centripetal")]:
        Select(driver.find_element("id", control)).select_by_value(value)
        state = settle(driver)
        assert state["input"][control] == value
        assert state["result"] == curve_to_dict(curve_of(state["input"]), 15)
    reset(driver)
    Select(driver.find_element("id", "weights")).select_by_value("custom")
    box = driver.find_element("id", "w-2")
    box.clear()
    box.send_keys("3", Keys.TAB)
    state = settle(driver)
    assert state["input"]["weights"][2] == "3" and state["result"]["weights"][2]["exact"] == "3"
    assert_screen_matches_library(driver, state)
    driver.find_element("id", "symbolic").click()
    settle(driver)
    x = driver.execute_script("return document.querySelector('.quantity[data-quantity=\"x(u)\"] .math').dataset.latex")
    assert x == latex.coordinate_functions(curve_of(state["input"]), digits=6, symbolic_weights=True) and "w_{0}" in x
    driver.find_element("id", "symbolic").click()
    degree = driver.find_element("id", "degree")
    degree.clear()
    degree.send_keys("20", Keys.TAB)
    settle(driver)
    message = driver.find_element("css selector", '.error[data-for="degree"]').text
    assert message == "DegreeError: degree must be from 1 to 15 (the web app's limit), got 20"
    screenshot(driver, "03-options")


def test_nine_methods_with_metrics(session):
    driver, _, _ = session
    reset(driver, points=[["0", "0"], ["1", "2"], ["3", "2"], ["4", "0"], ["6", "1"]], degree=2)
    driver.find_element("id", "show-methods").click()
    wait_for(driver, "window.symnurbs.methods()", "the nine methods' table", limit=300)
    table = driver.execute_script("return window.symnurbs.methods().table")
    assert [m["number"] for m in table["methods"]] == list(range(1, 10))
    rows = driver.execute_script("return document.querySelectorAll('#metrics tr[data-method]').length")
    curves = driver.execute_script("return document.querySelectorAll('svg.view .method-curve').length")
    ok = sum(m["status"] == "ok" for m in table["methods"])
    assert rows == 9 and curves == ok and ok >= 6
    screenshot(driver, "04-methods")
    driver.find_element("id", "show-methods").click()


def test_nine_methods_table_is_the_compare_document(session):
    """The metrics beside the overlay are the numbers of ``symnurbs compare``: the
    table the page got is the library's comparison document, and every cell shows
    its value and rank."""
    from symnurbs.quality.methods import compare_methods, comparison_to_dict

    driver, _, _ = session
    points = [["0", "0"], ["1", "2"], ["3", "2"], ["4", "0"], ["6", "1"]]
    reset(driver, points=points, degree=2)
    driver.find_element("id", "show-methods").click()
    wait_for(driver, "window.symnurbs.methods()", "the nine methods' table", limit=300)
    table = driver.execute_script("return window.symnurbs.methods().table")
    expected = comparison_to_dict(compare_methods(points, 2, "centroid"), 6)
    expected["data"]["source"] = "the request body"
    assert table == expected
    cells = driver.execute_script("return [...document.querySelectorAll('#metrics tr[data-method]')]"
                                  ".map(r => [...r.querySelectorAll('td')].slice(3).map(td => td.textContent))")
    for row, method in zip(cells, expected["methods"]):
        if method["metrics"]:
            keys = [m["key"] for m in expected["metrics"]]
            assert row == [f"{method['metrics'][k]['value']} [{method['metrics'][k]['rank']}]" for k in keys]
    driver.find_element("id", "show-methods").click()


@pytest.mark.parametrize("points, degree, param, weights", [
    (THESIS, 3, "uniform", "centroid"),
    ([["0", "0", "0"], ["1", "2", "1"], ["3", "2", "-1"], ["4", "0", "2"], ["6", "1", "0"], ["7", "3", "1"]], 3,
     "centripetal", "centroid"),
    ([[str(i), str((i * 7) % 11)] for i in range(50)], 3, "chord", "unit"),
])
def test_the_drawn_curve_is_the_librarys(session, points, degree, param, weights):
    """The page draws from /api/preview's certified decimals of knots, weights and
    control points (span polynomials by the Cox-de Boor recursion in floating point,
    geometry.js coordinatesOf); the drawn C(u) is the library's to drawing accuracy."""
    driver, _, _ = session
    body = {"points": points, "degree": degree, "parametrization": param, "knots": "uniform", "weights": weights}
    us = [k / 37 for k in range(38)]
    drawn = driver.execute_async_script(
        "const [body, us, done] = arguments; const G = window.symnurbsGeometry;"
        "fetch('/api/preview', {method: 'POST', body: JSON.stringify(body), headers: {'Content-Type': 'application/json'}})"
        ".then(r => r.json()).then(pv => { const spans = G.coordinatesOf(pv).map(G.spanOf);"
        "done(us.map(u => { const j = Math.max(0, spans.findIndex((s, k) => (u >= s.a && u < s.b) || k === spans.length - 1));"
        "return G.evalSpan(spans[j], u).C; })); })", body, us)
    curve = curve_of(body)
    assert len(curve.coordinates()) == len(driver.execute_async_script(
        "const [body, done] = arguments;"
        "fetch('/api/preview', {method: 'POST', body: JSON.stringify(body), headers: {'Content-Type': 'application/json'}})"
        ".then(r => r.json()).then(pv => done(window.symnurbsGeometry.coordinatesOf(pv)))", body))
    extent = max(max(float(sympy.Rational(q[d])) for q in points) - min(float(sympy.Rational(q[d])) for q in points)
                 for d in range(len(points[0])))
    for u, c in zip(us, drawn):
        exact = [float(x.decimal(17)) for x in curve(sympy.Rational(*u.as_integer_ratio()))]  # the very u drawn
        assert max(abs(a - b) for a, b in zip(c, exact)) < 1e-9 * extent, (u, c, exact)


def test_hover_shows_certified_values_and_explain_steps(session):
    from selenium.webdriver import ActionChains

    driver, _, _ = session
    state = reset(driver)
    svg = driver.find_element("css selector", "svg.view")
    x, y = driver.execute_script("const p = document.querySelector('svg.view .curve').getAttribute('points').split(' ')"
                                 "[130].split(','); return [+p[0], +p[1]]")
    ActionChains(driver).move_to_element_with_offset(svg, int(x - svg.size["width"] / 2),
                                                     int(y - svg.size["height"] / 2)).perform()
    text = wait_for(driver, "document.getElementById('hover').textContent.startsWith('u = ') && "
                    "document.getElementById('hover').textContent", "the values under the cursor")
    u = text.split()[2]
    curve = curve_of(state["input"])
    assert f"C(u) = ({', '.join(c.decimal(15) for c in curve(u))})" in text
    wait_for(driver, "document.querySelector('#basis .span-highlight')", "the span under the cursor shaded")
    settle(driver)
    driver.find_element("xpath", "//button[@class='explain-id' and text()='w[3]']").click()
    wait_for(driver, "window.symnurbs.lastExplain && window.symnurbs.lastExplain.id === 'w[3]'", "explain w[3]")
    steps = symnurbs.explain("w[3]", data=state["input"]["points"]).steps
    assert driver.execute_script("return document.querySelectorAll('#explain li').length") == len(steps)
    assert driver.execute_script("return document.querySelectorAll('#explain .katex-html').length") == len(steps)
    screenshot(driver, "05-hover-explain")


def test_upload_a_bad_and_a_3d_csv(session, tmp_path):
    driver, _, _ = session
    reset(driver)
    bad = tmp_path / "bad.csv"
    bad.write_text("x,y\n1,2\n3,four\n5,6\n")
    driver.find_element("id", "upload").send_keys(str(bad))
    message = wait_for(driver, "document.getElementById('upload-error').textContent", "the upload's message")
    with pytest.raises(ValueError) as error:
        parse_table(bad.read_text(), name="'bad.csv'")
    assert message == f"InputError: {error.value}"
    good = tmp_path / "space.csv"
    good.write_text("x y z\n0 0 0\n1 2 1\n3 2 -1\n4 0 2\n5 1 0\n")
    driver.find_element("id", "upload").send_keys(str(good))
    wait_for(driver, "window.symnurbs.state().input.points.length === 5", "the 3-D points")
    state = settle(driver)
    assert state["result"]["dimension"] == 3
    assert state["result"] == curve_to_dict(curve_of(state["input"]), 15)
    assert driver.execute_script("return document.querySelectorAll('svg.view').length") == 3
    assert "x–y, x–z and y–z views" in driver.find_element("id", "view-note").text
    screenshot(driver, "06-3d")


def test_a_self_contained_page(session, tmp_path):
    from symnurbs.cli import main

    driver, url, urls = session
    urls += requested_urls(driver)  # the server's part so far
    data = tmp_path / "four.csv"
    data.write_text("0 0\n1 2\n3 2\n4 0\n")
    page = tmp_path / "four.html"
    assert main(["page", str(data), "-o", str(page), "--degree", "2", "--weights", "unit"]) == 0
    driver.get(page.as_uri())
    state = settle(driver)
    curve = symnurbs.interpolate([[0, 0], [1, 2], [3, 2], [4, 0]], 2, weights="unit")
    assert state["result"] == curve_to_dict(curve, 15)
    assert_screen_matches_library(driver, state)
    driver.execute_script("window.symnurbs.hover(0.25)")
    text = wait_for(driver, "document.getElementById('hover').textContent.includes('doubles') && "
                    "document.getElementById('hover').textContent", "C(u) from the generated module")
    shown = text.split("C(u) ≈ (")[1].split(")")[0].split(", ")
    exact = curve("1/4")
    assert [c.exact for c in exact] == [sympy.Rational(5, 8), sympy.Rational(27, 16)]
    assert [float(x) for x in shown] == [float(c.decimal(17)) for c in exact]  # the module's doubles, to the last bit
    driver.find_element("xpath", "//button[@class='explain-id' and text()='P[1].y']").click()
    wait_for(driver, "window.symnurbs.lastExplain && window.symnurbs.lastExplain.id === 'P[1].y'", "explain P[1].y")
    assert driver.execute_script("return document.querySelectorAll('#explain li').length") == \
        len(symnurbs.explain("P[1].y", data=[[0, 0], [1, 2], [3, 2], [4, 0]], degree=2, weights="unit").steps)
    page_urls = requested_urls(driver)
    assert page_urls and all(u.startswith(("file:", "data:", "blob:")) for u in page_urls), page_urls
    screenshot(driver, "07-page")
    driver.get(url)
    settle(driver)


WIDGET_HOST = """<!doctype html><meta charset="utf-8"><body><div id="host"></div><script type="module">
const state = %s, listeners = {};
window.sets = [];
const model = {
  get: (k) => state[k],
  set: (k, v) => { state[k] = v; window.sets.push([k, JSON.parse(JSON.stringify(v))]); },
  save_changes: () => {},
  on: (ev, f) => { (listeners[ev] = listeners[ev] || []).push(f); },
  off: () => {},
};
window.answer = (result) => { state.result = result; (listeners["change:result"] || []).forEach((f) => f()); };
const source = %s;
const module = await import(URL.createObjectURL(new Blob([source], {type: "text/javascript"})));
module.default.render({model, el: document.getElementById("host")});
window.rendered = true;
</script>"""


def test_the_widget_front_end(session, tmp_path):
    """The anywidget front end with a model standing in for the comm: a real drag sets
    the model's input; the Python side's answer to it redraws the curve."""
    import json

    from selenium.webdriver import ActionChains

    driver, url, urls = session
    urls += requested_urls(driver)
    explorer = symnurbs.explore(thesis.POINTS)
    host = tmp_path / "widget.html"
    host.write_text(WIDGET_HOST % (json.dumps({"input": explorer.input, "result": explorer.result, "error": {}}),
                                   json.dumps(explorer._esm)))
    driver.get(host.as_uri())
    wait_for(driver, "window.rendered && document.querySelector('.curve')", "the widget drawn")
    point = driver.find_element("css selector", '[data-point-index="3"]')
    ActionChains(driver).move_to_element(point).click_and_hold().move_by_offset(30, 20).pause(0.1) \
        .move_by_offset(10, 10).release().perform()
    sent = wait_for(driver, "window.sets.length && window.sets[window.sets.length - 1]", "the input sent")
    assert sent[0] == "input"
    moved = sent[1]["points"]
    assert moved[3] != THESIS[3] and moved[:3] == THESIS[:3] and float(moved[3][0]) > 4
    explorer.input = sent[1]  # the comm's work: Python computes the curve
    assert explorer.points[3] == tuple(sympy.Rational(c) for c in moved[3])
    driver.execute_script("window.answer(arguments[0])", explorer.result)
    polygon = driver.execute_script("return document.querySelector('.control-polygon').getAttribute('points')")
    assert len(polygon.split()) == 9
    screenshot(driver, "08-widget")
    assert all(u.startswith(("file:", "data:", "blob:")) for u in requested_urls(driver))
    driver.get(url)
    settle(driver)
