"""Checking hand derivations and reproducing the thesis (the errata report).

* :mod:`~symnurbs.checking.formula` -- the restricted grammar for claims (no ``eval``);
* :mod:`~symnurbs.checking.quantities` -- the quantities of a construction, named by id;
* :mod:`~symnurbs.checking.verdicts` -- exact comparisons behind the verdicts;
* :mod:`~symnurbs.checking.claims` -- reading a claimed formula coefficient by coefficient;
* :mod:`~symnurbs.checking.verify` -- :func:`check`, a claim against the exact value;
* :mod:`~symnurbs.checking.pieces` -- whole-function claims, a verdict per piece;
* :mod:`~symnurbs.checking.diagnose` -- where a wrong hand derivation went wrong (with
  :mod:`~symnurbs.checking.diagnose_slips`: slips in the sums of H, U and T);
* :mod:`~symnurbs.checking.explain` -- :func:`explain`, a derivation step by step, with
  :mod:`~symnurbs.checking.derive_data` (H, U, T, w), :mod:`~symnurbs.checking.derive_basis`
  (N, R, matrix entries) and :mod:`~symnurbs.checking.derive_system` (P, x(u)), whose rows
  and elimination :mod:`~symnurbs.checking.derive_rows` takes from the construction, and
  :mod:`~symnurbs.checking.steps` (the steps' values and writers; imports run steps ←
  derive_* ← explain);
* :mod:`~symnurbs.checking.report` -- the thesis line by line, with its errata, and
  :mod:`~symnurbs.checking.prose_claims` (computed by :mod:`~symnurbs.checking.prose_checks`)
  -- its statements beyond numbers and formulas: matrix structure, terms of sums, clamped ends.

It builds on :mod:`symnurbs.construction` and :mod:`symnurbs.kernel`.
"""

from .explain import Derivation, explain
from .formula import parse
from .prose_claims import ProseClaim, prose_claims
from .report import Report, thesis_report
from .verify import VERDICTS, Check, Construction, check, quantity, quantity_ids

__all__ = ["parse", "check", "explain", "Derivation", "Check", "Construction", "quantity", "quantity_ids", "VERDICTS", "Report",
           "thesis_report", "ProseClaim", "prose_claims"]
