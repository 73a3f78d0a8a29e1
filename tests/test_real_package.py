"""The kernel's Real in one place: the package's parts import in one direction,
the precision loop is written once (``kernel.interval.at_rising_precision``),
and a Real's given state never changes after construction."""

from __future__ import annotations

import ast
from fractions import Fraction
from pathlib import Path

import pytest
import sympy

import symnurbs
from symnurbs.errors import CertificationError
from symnurbs.kernel.interval import Interval, PrecisionTooLow, at_rising_precision, ladder
from symnurbs.kernel.real import DeferredReal, Real

PACKAGE = Path(symnurbs.__file__).parent
REAL = PACKAGE / "kernel" / "real"


# -- the one precision loop ---------------------------------------------------------


def test_the_loop_answers_at_the_first_precision_that_settles():
    seen = []

    def compute(prec):
        seen.append(prec)
        return "settled" if prec >= 500 else None

    assert at_rising_precision(compute, start=64) == "settled"
    assert seen == [64, 128, 256, 512]


def test_a_precision_too_low_is_skipped_not_fatal():
    def compute(prec):
        if prec < 256:
            raise PrecisionTooLow("divisor contains zero")
        return prec

    assert at_rising_precision(compute, start=64) == 256


def test_the_exact_decision_comes_after_the_precisions_given_and_once():
    calls = []

    def decide():
        calls.append(len(tried))
        return None

    tried = []
    assert at_rising_precision(lambda p: tried.append(p), precisions=(1, 2, 3, 4), decide=decide,
                               decide_after=2) is None
    assert calls == [2] and tried == [1, 2, 3, 4]
    calls.clear(), tried.clear()
    assert at_rising_precision(lambda p: tried.append(p), precisions=(1, 2, 3), decide=decide) is None
    assert calls == [3]  # without decide_after: when the ladder ends
    assert at_rising_precision(lambda p: None, precisions=(1, 2, 3), decide=lambda: 0, decide_after=1) == 0


def test_without_an_answer_the_loop_names_what_it_could_not_certify():
    with pytest.raises(CertificationError, match=r"could not certify 15 significant digits within 16384 bits: "
                                                 "a tie"):
        at_rising_precision(lambda p: None, what="15 significant digits", because="a tie")
    assert at_rising_precision(lambda p: None) is None


def test_the_ladder_is_the_one_of_the_kernel():
    tried = []
    at_rising_precision(tried.append, start=100)
    assert tuple(tried) == ladder(100) == (100, 200, 400, 800, 1600, 3200, 6400, 12800)


def test_no_module_of_the_kernel_or_the_converted_callers_writes_the_loop_again():
    files = [*(PACKAGE / "kernel").rglob("*.py"), PACKAGE / "checking" / "verdicts.py",
             PACKAGE / "io" / "advice.py", PACKAGE / "io" / "export" / "accuracy.py"]
    loops = [f"{path.relative_to(PACKAGE)}:{n}" for path in files if path.name != "interval.py"
             for n, line in enumerate(path.read_text().splitlines(), 1) if "except PrecisionTooLow" in line]
    assert not loops, loops


# -- one direction -----------------------------------------------------------------


ORDER = ["convert", "decimals", "protocol", "value"]


def _siblings(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            found.add(node.module or "")
    return found


def test_each_part_imports_only_the_parts_before_it():
    for k, part in enumerate(ORDER):
        later = set(ORDER[k:])
        assert not _siblings(REAL / f"{part}.py") & later, part
    assert {p.stem for p in REAL.glob("*.py")} == {"__init__", *ORDER}


def test_nothing_fills_placeholders_at_import():
    for path in REAL.glob("*.py"):
        text = path.read_text()
        assert "register(" not in text and "globals()" not in text, path.name


def test_the_package_exports_what_its_users_import():
    import symnurbs.kernel.real as real

    for name in real.__all__:
        assert hasattr(real, name), name
    assert real.Real is symnurbs.Real and issubclass(real.DeferredReal, real.Real)


# -- a value, not a container ------------------------------------------------------


GIVEN = ("_exact", "_exact_fn", "_enclose", "_ratio", "_text_fn")


def _given(x: Real) -> tuple:
    return tuple(getattr(x, name) for name in GIVEN)


def _values():
    root2 = Real.from_expr(sympy.sqrt(2))
    certified = Real.certified(lambda prec: Interval.enclose(3, prec).sqrt())
    deferred = Real.deferred(lambda: Real.from_expr(sympy.sqrt(5)), lambda prec: Interval.enclose(5, prec).sqrt())
    return [root2, certified, deferred, root2 - 1, certified * 2, Real.rational(Fraction(7, 3))]


def test_using_a_value_leaves_what_it_was_given_unchanged():
    for x in _values():
        before = _given(x)
        x.decimal(30), x.decimal_places(12), float(x), x.sign(), hash(x), x == 1, x < 2, repr(x)
        (x + 1).decimal(10), abs(-x).decimal(10)
        assert _given(x) == before, repr(x)


def test_only_init_and_settle_write_what_is_known_of_a_real():
    """``_rational`` and ``_zero`` grow only through ``__init__`` and ``settle``;
    everything else a method writes is a ``_memo_`` field (DeferredReal's
    ``_made``, its exact form once built, likewise)."""
    writers = []
    for path in REAL.glob("*.py"):
        for func in ast.walk(ast.parse(path.read_text())):
            if not isinstance(func, ast.FunctionDef):
                continue
            for node in ast.walk(func):
                targets = node.targets if isinstance(node, ast.Assign) else (
                    [node.target] if isinstance(node, (ast.AnnAssign, ast.AugAssign)) else [])
                for target in targets:
                    for t in (target.elts if isinstance(target, ast.Tuple) else [target]):
                        if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name) and t.value.id == "self":
                            if func.name in ("__init__", "settle") or t.attr.startswith("_memo_"):
                                continue
                            if t.attr == "_made" and func.name == "_value":
                                continue
                            writers.append(f"{path.name}:{node.lineno} {func.name} writes {t.attr}")
    assert not writers, writers


def test_a_proven_tie_is_settled_once_as_that_rational():
    class Tied(Real):
        __slots__ = ()

        def _equals_rational(self, t):
            return t == Fraction(1, 8)

    width = Fraction(1, 2**400)
    tie = Tied(enclose=lambda prec: _box(Fraction(1, 8) - width, Fraction(1, 8) + width, prec))
    assert tie.decimal(2) == "0.12"  # to nearest, ties to even
    assert tie.fraction == Fraction(1, 8) and tie.is_zero() is False


def _box(lo: Fraction, hi: Fraction, prec: int) -> Interval:
    a, b = Interval.enclose(lo, prec), Interval.enclose(hi, prec)
    return Interval((a.mpi[0], b.mpi[1]), prec)


def test_deferred_values_still_certify_without_building():
    value = DeferredReal(lambda: pytest.fail("built"), lambda prec: Interval.enclose(2, prec).sqrt())
    assert value.decimal(40) == "1.414213562373095048801688724209698078570"
    assert value.decimal_places(5) == "1.41421" and value.is_zero() is False and not value.is_built


def test_settle_records_a_decision_and_known_zero_reads_it_without_computing():
    x = Real.certified(lambda prec: pytest.fail("enclosed"))
    assert x.known_zero is None
    x.settle(zero=False)
    assert x.known_zero is False and x.fraction is None
    y = Real.certified(lambda prec: pytest.fail("enclosed"))
    y.settle(zero=True)
    assert y.known_zero is True and y.fraction == 0 and y.decimal(5) == "0"
    z = Real.certified(lambda prec: pytest.fail("enclosed"))
    z.settle(rational=Fraction(3, 8))
    assert z.fraction == Fraction(3, 8) and z.decimal(2) == "0.38" and z.known_zero is False
    d = DeferredReal(lambda: pytest.fail("built"), lambda prec: pytest.fail("enclosed"))
    d.settle(zero=True)
    assert d.is_built and d.is_zero() and d.decimal(3) == "0"


def test_a_rational_knows_whether_it_is_zero():
    """Real.rational(q).is_zero() is the answer (no decision left open)."""
    assert Real.rational(4).is_zero() is False
    assert Real.rational(Fraction(-1, 3)).is_zero() is False
    assert Real.rational(0).is_zero() is True
    assert Real.from_expr(sympy.Rational(7, 2)).is_zero() is False
