"""symnurbs study: corpora, rows, rankings against `compare`, bad files, and the
statistics against SciPy on hand-made rank tables (docs/study.md)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from symnurbs.quality.methods import METRICS, compare_methods
from symnurbs.study.corpora import open_corpus, corpus_info, random_curve
from symnurbs.study.report import study_report
from symnurbs.study.results import Results
from symnurbs.study.runner import StudyOptions, run_study
from symnurbs.study.statistics import analyse, average_ranks, competition_ranks, rank_table

pytest.importorskip("dask.distributed", reason="symnurbs study needs the 'study' extra")

#: A small corpus: three shapes nobody tuned (a zigzag, an arch, a hook), 4-5 points.
SMALL = {
    "zigzag.csv": "x,y\n0,0\n1,2\n3,3\n4,1\n",
    "arch.json": '[[0, 0], [1, "3/2"], [3, 2], [5, 1], [6, 0]]',
    "hook.csv": "0 0\n2 1\n3 3\n2 5\n",
}


def _folder(tmp_path, files):
    folder = tmp_path / "corpus"
    folder.mkdir()
    for name, text in files.items():
        (folder / name).write_text(text)
    return folder


def test_a_small_corpus_on_a_local_cluster_of_two_ranks_as_compare_does(tmp_path):
    folder = _folder(tmp_path, SMALL)
    corpus = open_corpus(str(folder))
    options = StudyOptions(tuple(range(1, 10)), (2,), ("centroid",))
    with Results(tmp_path / "r.sqlite", create=True) as results:
        summary = run_study(corpus, results, options, workers=2)
        rows = results.rows()
    assert summary == {"tasks": 3, "rows": 27, "workers": 2}
    assert len(rows) == 27 and len({(r["dataset"], r["method"]) for r in rows}) == 27
    mean_from_compare = {key: {m: 0.0 for m in range(1, 10)} for key in (m.key for m in METRICS)}
    for name in sorted(SMALL):
        points = next(d.points for d in corpus if d.name == name)
        comparison = compare_methods(points, 2, weights="centroid")
        mine = [r for r in rows if r["dataset"] == name]
        for metric in METRICS:
            values = {r["method"]: r[metric.key] for r in mine if r[metric.key] is not None}
            assert competition_ranks(values) == comparison.ranks[metric.key], (name, metric.key)
            for r in mine:
                expected = comparison.method(r["method"]).value(metric.key)
                assert r[metric.key] == (None if expected is None else float(expected))
            for m, rank in average_ranks(comparison.ranks[metric.key]).items():
                mean_from_compare[metric.key][m] += rank / len(SMALL)
        assert {r["status"] for r in mine} == {"ok"}
    report = study_report(rows, {"options": options.to_json(str(folder))})
    for metric in METRICS:
        got = report["configurations"][0]["metrics"][metric.key]["mean_rank"]
        assert got == pytest.approx({str(m): v for m, v in mean_from_compare[metric.key].items()}, abs=1e-12)


BAD = {
    "empty.csv": "",
    "words.csv": "1,2\n3,abc\n5,6\n",
    "two.csv": "0,0\n1,1\n",
    "repeated.csv": "0,0\n1,2\n1,2\n3,1\n4,3\n",
    "good.csv": "0,0\n1,2\n3,3\n4,1\n",
}


def test_bad_files_are_rows_with_their_cause_and_the_good_one_is_all_there(tmp_path):
    folder = _folder(tmp_path, BAD)
    corpus = open_corpus(str(folder))
    options = StudyOptions((1, 2, 4), (2,), ("unit",))
    with Results(tmp_path / "r.sqlite", create=True) as results:
        run_study(corpus, results, options, workers=0)
        rows = results.rows()
    status = {(r["dataset"], r["method"]): r["status"] for r in rows}
    assert len(rows) == 15
    for m in (1, 2, 4):
        assert status["empty.csv", m] == "unreadable: no data points in " + repr(str(folder / "empty.csv")) + ": it is empty"
        assert status["words.csv", m].startswith("unreadable: line 2 of ") and "'abc'" in status["words.csv", m]
        assert status["two.csv", m] == "too few points"
        assert status["good.csv", m] == "ok"
    assert status["repeated.csv", 2] == "zero chord length"  # chord-length parameters of a repeated point
    good = [r for r in rows if r["dataset"] == "good.csv"]
    assert all(r[key] is not None for r in good for key in ("arc_length_excess", "bending_energy", "speed_ratio"))
    failed = [r for r in rows if r["status"] != "ok"]
    assert all(r["error"] and all(r[m.key] is None for m in METRICS) for r in failed)


def test_corpora_nobody_here_designed():
    pytest.importorskip("fontTools")
    pytest.importorskip("matplotlib")
    glyphs = open_corpus("glyphs")
    info = corpus_info(glyphs)
    assert info["datasets"] > 5000 and info["dimensions"] == [2]
    letter_o = [d for d in glyphs if d.name.startswith("DejaVuSans/o/")]
    assert len(letter_o) == 2  # the outer and the inner contour of "o"
    from fontTools.ttLib import TTFont
    import matplotlib
    from pathlib import Path

    font = TTFont(str(Path(matplotlib.get_data_path()) / "fonts/ttf/DejaVuSans.ttf"))
    coordinates, ends, flags = font["glyf"]["H"].getCoordinates(font["glyf"])
    on_curve = [tuple(map(str, p)) for p, f in zip(coordinates, flags) if f & 1]
    h = [d for d in glyphs if d.name.startswith("DejaVuSans/H/")]
    assert [p for d in h for p in d.points] == on_curve and len(on_curve) == 12
    small, large = open_corpus("random:3:7"), open_corpus("random:50:7")
    assert small.datasets == large.datasets[:3] and small.datasets != open_corpus("random:3:8").datasets
    assert all(5 <= len(d.points) <= 9 for d in large)
    assert random_curve(7, 2) == large.datasets[2].points


def test_competition_ranks_tie_as_compare_does():
    assert competition_ranks({1: 2.0, 2: 1.0, 3: 1.0 + 1e-13, 4: 1.0 + 1e-11}) == {2: 1, 3: 1, 4: 3, 1: 4}
    assert competition_ranks({1: 0.0, 2: 1e-300, 3: 0.0}) == {1: 1, 3: 1, 2: 3}
    assert competition_ranks({1: 3, 2: 3, 3: 0}) == {3: 1, 1: 2, 2: 2}
    assert average_ranks({3: 1, 1: 2, 2: 2, 4: 4}) == {3: 1, 1: 2.5, 2: 2.5, 4: 4}


def _rows(table, methods):
    return [{"dataset": f"d{i}", "degree": 3, "weights": "centroid", "method": m, "status": "ok", "x": v}
            for i, values in enumerate(table) for m, v in zip(methods, values)]


def test_the_statistics_against_scipy_on_a_hand_made_rank_table():
    from scipy import stats

    methods = (4, 1, 2, 7)  # very precise, medium, imprecise, imprecise
    table = [[1, 2, 3, 4], [1, 3, 2, 4], [2, 1, 3, 4], [1, 2, 4, 3], [1, 2, 3, 4], [2, 1, 4, 3]]
    names, ranks, left_out = rank_table(_rows(table, methods), "x", methods)
    assert ranks == table and left_out == 0
    out = analyse(ranks, methods)
    n, k = 6, 4
    sums = [sum(row[j] for row in table) for j in range(k)]  # 8, 11, 19, 22
    assert sums == [8, 11, 19, 22]
    chi2 = 12 / (n * k * (k + 1)) * sum(s * s for s in sums) - 3 * n * (k + 1)
    assert out["friedman"]["statistic"] == pytest.approx(chi2) == pytest.approx(13.0)
    assert out["friedman"]["p_value"] == pytest.approx(stats.chi2.sf(13.0, 3))
    assert out["mean_rank"] == {"4": 8 / 6, "1": 11 / 6, "2": 19 / 6, "7": 22 / 6}
    assert out["win_rate"] == {"4": 4 / 6, "1": 2 / 6, "2": 0.0, "7": 0.0}
    assert out["pairwise_better"]["4"]["1"] == 4 / 6 and out["pairwise_better"]["1"]["4"] == 2 / 6
    se = math.sqrt(k * (k + 1) / (6 * n))
    assert out["critical_difference"] == pytest.approx(2.569 * se, abs=1e-3)  # q_0.05 of Demsar's table, k = 4
    for a, b in [("4", "7"), ("4", "2"), ("1", "7"), ("4", "1")]:
        q = abs(out["mean_rank"][a] - out["mean_rank"][b]) / se * math.sqrt(2)
        assert out["nemenyi"][a][b] == pytest.approx(stats.studentized_range.sf(q, k, math.inf), rel=1e-3)
    assert out["nemenyi"]["4"]["7"] < 0.05 < out["nemenyi"]["4"]["1"]
    for m in out["mean_rank"]:
        low, high = out["mean_rank_ci95"][m]
        assert low <= out["mean_rank"][m] <= high and 1 <= low and high <= 4
    g = out["thesis_grouping"]
    group_means = [[row[0], row[1], (row[2] + row[3]) / 2] for row in table]
    page = stats.page_trend_test(group_means, predicted_ranks=[1, 2, 3])
    # by hand: each block's group means re-ranked ([1, 3, 3] -> [1, 2.5, 2.5]), rank sums 8, 10.5, 17.5,
    # L = sum over groups of predicted rank × rank sum
    assert page.statistic == 1 * 8 + 2 * 10.5 + 3 * 17.5 == g["page_trend"]["statistic"]
    assert g["page_trend"]["p_value"] == pytest.approx(page.pvalue)
    assert g["kendall_tau"]["statistic"] == pytest.approx(stats.kendalltau([0, 1, 2, 2], [8, 11, 19, 22]).statistic)
    assert g["pairs_within_groups_significantly_different"] == [0, 1]
    across = sum(out["nemenyi"][a][b] < 0.05 for a, b in [("4", "1"), ("4", "2"), ("4", "7"), ("1", "2"), ("1", "7")])
    assert g["pairs_across_groups_significant_in_thesis_direction"] == [across, 5]


def test_blocks_without_every_method_are_left_out_and_ties_share_their_rank():
    rows = _rows([[1.0, 2.0, 2.0], [3.0, 1.0, 2.0]], (4, 1, 2))
    rows[0]["status"] = "singular system"
    names, ranks, left_out = rank_table(rows, "x", (4, 1, 2))
    assert (names, ranks, left_out) == ([("d1", 3, "centroid")], [[3, 1, 2]], 1)
    rows[0]["status"] = "ok"
    assert rank_table(rows, "x", (4, 1, 2))[1] == [[1, 2.5, 2.5], [3, 1, 2]]


def test_the_command_line(tmp_path):
    folder = _folder(tmp_path, {"zigzag.csv": SMALL["zigzag.csv"], "two.csv": "0,0\n1,1\n"})
    out = tmp_path / "r.sqlite"
    command = [sys.executable, "-m", "symnurbs", "study", str(folder), "--out", str(out), "--methods", "1,4,7",
               "--degrees", "2", "--weights", "unit", "--workers", "0", "--report", str(tmp_path / "rep")]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "## A study of the nine methods over" in done.stdout and "too few points: 3" in done.stdout
    report = json.loads((tmp_path / "rep" / "report.json").read_text())
    assert report["rows"] == 6 and report["status"] == {"ok": 3, "too few points": 3}
    again = subprocess.run(command, capture_output=True, text=True)
    assert again.returncode == 2 and "exists: add --resume" in again.stderr and "Traceback" not in again.stderr
    info = subprocess.run([sys.executable, "-m", "symnurbs", "study", str(folder), "--corpus-info"],
                          capture_output=True, text=True)
    assert json.loads(info.stdout)["points"]["histogram"] == {"2": 1, "4": 1}
    bad = subprocess.run([sys.executable, "-m", "symnurbs", "study", "nowhere"], capture_output=True, text=True)
    assert bad.returncode == 2 and "no corpus 'nowhere'" in bad.stderr and "Traceback" not in bad.stderr
