"""Data files as people have them (issue 25): decimal commas with ';' separators,
every error with its line, trailing separators refused, plurals, repeated points noted."""

import io
from fractions import Fraction

import pytest

from symnurbs import cli
from symnurbs.construction.points import as_points
from symnurbs.errors import InputError
from symnurbs.io.data_files import decimal_commas, parse_table, read_points


def exact(rows):
    return [[Fraction(c) for c in row] for row in rows]


@pytest.mark.parametrize("text, points", [
    ("1,5;2\n0;0,25\n", [[Fraction(3, 2), 2], [0, Fraction(1, 4)]]),
    ("x;y\n1,5;2\n-0,5;7/2\n", [[Fraction(3, 2), 2], [Fraction(-1, 2), Fraction(7, 2)]]),
    ("1,5 ; 2\n3;4\n", [[Fraction(3, 2), 2], [3, 4]]),          # spaces around ';'
    ("1,5;2;0\n3;4;1,25\n", [[Fraction(3, 2), 2, 0], [3, 4, Fraction(5, 4)]]),  # 3-D
    ("# měřené body\n0;0\n1;1e-1\n", [[0, 0], [1, Fraction(1, 10)]]),
])
def test_semicolon_files_are_read_with_decimal_commas(text, points):
    assert exact(parse_table(text).rows) == points


def test_comma_files_without_semicolons_keep_commas_as_separators():
    assert exact(parse_table("1,5\n2, 3\n").rows) == [[1, 5], [2, 3]]
    assert exact(parse_table("1,5\n2, 3\n", decimal_comma=False).rows) == [[1, 5], [2, 3]]


def test_decimal_comma_forced_reads_whitespace_separated_decimal_commas():
    text = "0 0\n1,5 2\n3 0,5\n"
    assert exact(parse_table(text, decimal_comma=True).rows) == [[0, 0], [Fraction(3, 2), 2], [3, Fraction(1, 2)]]
    with decimal_commas(True):
        assert exact(parse_table(text).rows)[1] == [Fraction(3, 2), 2]
    # without it, line 2 (1,5 2) is three coordinates
    with pytest.raises(InputError, match=r"^line 2 of input has 3 coordinates, but the first point \(line 1\) has 2$"):
        parse_table(text)


def test_the_cli_option_forces_decimal_commas(tmp_path, capsys):
    path = tmp_path / "p.csv"
    path.write_text("0 0\n1,5 2\n3 0\n")
    assert cli.main(["interpolate", str(path), "--degree", "2", "--weights", "unit", "--decimal-comma"]) == 0
    out = capsys.readouterr().out
    assert "Q_1 = [3/2; 2]" in out
    assert cli.main(["interpolate", str(path), "--degree", "2"]) == 2
    assert "line 2 of" in capsys.readouterr().err
    # the option is scoped to the command: a later call detects again
    assert cli.main(["interpolate", str(path), "--degree", "2"]) == 2
    capsys.readouterr()


@pytest.mark.parametrize("text, message", [
    ("0,0\n1,2;\n", r"^line 2 of 'p.csv' ends with the separator ';': a coordinate is missing after it"),
    ("0,0\n1,2,\n", r"^line 2 of 'p.csv' ends with the separator ','"),
    ("0;0\n;1;2\n", r"^line 2 of 'p.csv' starts with the separator ';'"),
    ("0,0\n1,,2\n", r"^line 2 of 'p.csv' has two separators with no coordinate between them \(',,'\)"),
    ("0;0\n1;;2\n", r"^line 2 of 'p.csv' has two separators with no coordinate between them \(';;'\)"),
    ("0,0\n# c\n1,2,3\n", r"^line 3 of 'p.csv' has 3 coordinates, but the first point \(line 1\) has 2$"),
    ("0,0\n\n1\n", r"^line 3 of 'p.csv' has 1 coordinate, but the first point \(line 1\) has 2$"),
    ("5\n1,2\n", r"^line 1 of 'p.csv' has 1 coordinate: a point needs at least 2$"),
    ("x,y\n1\n", r"^line 2 of 'p.csv' has 1 coordinate, but the header on line 1 names 2 columns \(x, y\)$"),
    ("0;0\n1,5;2,5,5\n", r"^line 2 of 'p.csv': coordinate 1 of Q_1 must be a decimal .*got '2,5,5' "
                         r"\(read with decimal commas: line 1 separates by ';'\)$"),
    ("0;0\n1,5;2\n1,5\n", r"^line 3 of 'p.csv' has 1 coordinate, but the first point \(line 1\) has 2 "
                          r"\(read with decimal commas: line 1 separates by ';'\)$"),
    ("0;0\n1;a\n", r"^line 2 of 'p.csv': coordinate 1 of Q_1 must be a decimal or a fraction such as 7/2, got 'a'$"),
])
def test_every_data_error_names_its_line(text, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.csv").write_text(text)
    with pytest.raises(InputError, match=message):
        read_points("p.csv")


def test_the_cli_reports_the_line_without_a_traceback(tmp_path, capsys):
    path = tmp_path / "p.csv"
    path.write_text("0;0\n1;2;\n")
    assert cli.main(["compare", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: error: line 2 of ") and "Traceback" not in err


def test_plurals_in_the_library_message():
    with pytest.raises(InputError, match=r"^ragged data: Q_1 has 1 coordinate, Q_0 has 2"):
        as_points([(0, 0), (1,)])
    with pytest.raises(InputError, match=r"^ragged data: Q_1 has 3 coordinates, Q_0 has 2"):
        as_points([(0, 0), (1, 2, 3)])


def test_repeated_consecutive_points_are_a_note(tmp_path, capsys):
    table = parse_table("0 0\n1 2\n\n1 2\n3 0\n3 0\n1 2\n", name="'p.csv'")
    assert len(table.notes) == 2       # (1, 2) twice in a row, (3, 0) twice; the last (1, 2) is not consecutive
    assert table.notes[0].startswith("lines 2 and 4 of 'p.csv' are the same point (Q_1 = Q_2 = (1, 2)): "
                                     "with uniform parameters the curve passes it twice in a row, "
                                     "with a loop or a cusp there")
    assert table.notes[1].startswith("lines 5 and 6 of 'p.csv' are the same point (Q_3 = Q_4 = (3, 0))")
    assert parse_table("0 0\n1/2 1\n0.5 1\n").notes[0].startswith("lines 2 and 3")  # equal as numbers
    assert parse_table("[[0, 0], [1, 1], [1.0, 1]]").notes[0].startswith("points 1 and 2 of input")
    assert parse_table("0 0\n1 1\n2 0\n").notes == ()
    stream = io.StringIO()
    path = tmp_path / "p.csv"
    path.write_text("0 0\n1 2\n1 2\n3 0\n")
    read_points(str(path), notes=stream)
    assert stream.getvalue().startswith("symnurbs: note: lines 2 and 3 of ")
    assert cli.main(["interpolate", str(path), "--degree", "2", "--weights", "unit"]) == 0
    captured = capsys.readouterr()
    assert "symnurbs: note: lines 2 and 3" in captured.err and "Q_3 = [3; 0]" in captured.out


def test_a_failing_command_prints_its_error_alone(tmp_path, capsys):
    # chord parameters refuse the repeated point: one line, the error, no note beside it
    path = tmp_path / "p.csv"
    path.write_text("0 0\n1 2\n1 2\n3 0\n4 1\n")
    assert cli.main(["interpolate", str(path), "--param", "chord"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: error: zero chord: Q_1 and Q_2") and err.count("\n") == 1
    assert cli.main(["interpolate", str(path)]) == 0
    err = capsys.readouterr().err
    assert err.startswith("symnurbs: note: lines 2 and 3 of ") and err.count("\n") == 1


@pytest.mark.parametrize("text, message", [
    ('[[0, 0],\n [1, 2, 3]]', r"^line 2 of 'p.json' has 3 coordinates, but the first point \(line 1\) has 2$"),
    ('\n\n[\n  [0, 0],\n  [1, "a"]\n]', r"^line 5 of 'p.json': coordinate 1 of Q_1 must be a decimal .*got 'a'$"),
    ('[[0, 0], [1, true]]', r"^line 1 of 'p.json': coordinate 1 of Q_1 must be a number, got true$"),
    ('[[0, "x]"],\n [1, [2]]]', r"^line 1 of 'p.json': coordinate 1 of Q_0 must be a decimal .*got 'x\]'$"),
    ('[[0, 1],\n [1, [2]]]', r"^line 2 of 'p.json': coordinate 1 of Q_1 must be a number, got \[\"2\"\]$"),
    ('[[5]]', r"^line 1 of 'p.json' has 1 coordinate: a point needs at least 2$"),
    ('\n[[0, 0],\n [1 2]]', r"^broken JSON in 'p.json': .* at line 3, column"),
])
def test_json_errors_name_their_line(text, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.json").write_text(text)
    with pytest.raises(InputError, match=message):
        read_points("p.json")


def test_json_points_are_read_by_their_text():
    assert parse_table('[[0, "7/2"], [1.5, 2e-1]]').rows == [["0", "7/2"], ["1.5", "2e-1"]]
