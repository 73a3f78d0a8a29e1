"""What chapters 1-3 of the thesis state beyond their numbers and formulas --
the structure of the system's matrix, the terms listed inside displayed sums,
what a definition says a vector contains, monotonicity, clamped ends, positive
weights, Σ N = 1 -- each claim with its place, the Czech text, an English gloss,
and a verdict that symnurbs computes from the construction.

A verdict is ``holds``, ``holds with a qualification`` (true as the thesis means
it, with an exception the text does not make) or ``erratum``; :func:`prose_claims`
recomputes every one (cached), nothing here says "holds" in advance.

>>> claims = {c.id: c for c in prose_claims()}
>>> claims["claim[1.2].tridiagonal"].verdict
'erratum'
>>> claims["claim[Note 1].partition"].verdict
'holds'
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

from ..errors import SymnurbsError
from .prose_checks import (
    CLAIM_VERDICTS,
    EQ19_TERMS,
    ERRATUM,
    HOLDS,
    QUALIFIED,
    RIGHT_HAND_SIDE,
    T_SUM,
    check_basis_lists,
    check_clamped_ends,
    check_clamped_points,
    check_curve_ends,
    check_dependencies,
    check_eq5_index,
    check_eq19,
    check_equal_spans,
    check_equal_weights,
    check_knot_vectors,
    check_legs,
    check_parameter_steps,
    check_parameter_vectors,
    check_partition,
    check_positive_weights,
    check_rational_degree,
    check_right_hand_side,
    check_segment_count,
    check_segments,
    check_span_count,
    check_span_notation,
    check_t_sum,
    check_tridiagonal,
    check_weight_increase,
    parse_listed_points,
)

__all__ = ["HOLDS", "QUALIFIED", "ERRATUM", "CLAIM_VERDICTS", "ProseClaim", "prose_claims", "parse_listed_points",
           "claim_totals", "markdown_errata", "markdown_claims"]



@dataclass(frozen=True)
class ProseClaim:
    """One checkable statement of the thesis and what symnurbs computes for it."""

    id: str
    place: str
    quote: str  # the thesis's words (Czech), as printed
    gloss: str  # the same in English
    claim: str  # what the thesis claims, as a checkable statement
    verdict: str  # HOLDS, QUALIFIED or ERRATUM
    holds: str  # what holds, computed
    notes: tuple[str, ...] = ()

    @property
    def section(self) -> str:
        return re.sub(r"\s*\(.*\)$", "", self.place.split(",")[0].strip())

    def to_dict(self) -> dict:
        return {"id": self.id, "place": self.place, "quote": self.quote, "gloss": self.gloss, "claim": self.claim,
                "verdict": self.verdict, "holds": self.holds, "notes": list(self.notes)}


# -- the claims, in the order of the thesis ---------------------------------------------


@dataclass(frozen=True)
class _Spec:
    id: str
    place: str
    quote: str
    gloss: str
    claim: str
    check: Callable[[], tuple[str, str, list]]


_SPECS = (
    _Spec("claim[intro].rational", "Introduction (Úvod), paragraph 2",
          "Díky váhám je NURBS křivka analyticky vyjádřena racionálními funkcemi p-tého stupně.",
          "Thanks to the weights the NURBS curve is expressed analytically by rational functions of degree p.",
          "x(u), y(u) are rational functions of degree p on each segment", check_rational_degree),
    _Spec("claim[1].legs", "1 (introduction), paragraph 1; list of symbols",
          "Prostou interpolaci si vybíráme, pokud chceme, aby počet ramen řídicího polygonu byl roven počtu ramen "
          "definičního polygonu. … n — počet ramen řídicího nebo definičního polygonu",
          "Simple interpolation is chosen when the control polygon is to have as many legs as the data polygon; "
          "n is the number of legs of the control or the data polygon.",
          "the control polygon has as many legs as the data polygon, n", check_legs),
    _Spec("claim[1].clamped", "1 (introduction, Figure 1)",
          "Jedná se o ukotvenou křivku, protože prochází počátečním a koncovým řídicím bodem.",
          "It is a clamped curve, as it passes through the first and the last control point.",
          "the curve passes through P_0 and P_n: C(u_0) = P_0, C(u_m) = P_n", check_curve_ends),
    _Spec("claim[Def.1].H", "Def. 1; 3 (introduction)",
          "Nechť H je neklesající posloupnost n+1 reálných čísel h_0 ≤ h_1 ≤ … ≤ h_n. … Vektor parametrizace na "
          "stejném intervalu u ∈ ⟨0, 1⟩ určíme metodou uniformní, tětivovou a dostředivou",
          "H is a non-decreasing sequence of n+1 reals h_0 <= ... <= h_n; the parameter vectors of chapter 3 lie "
          "in ⟨0, 1⟩.",
          "each H of Def. 10-12 has n+1 values, non-decreasing, from 0 to 1", check_parameter_vectors),
    _Spec("claim[Def.2].U", "Def. 2",
          "Nechť U je neklesající posloupnost (m+1) reálných čísel u_0 ≤ u_1 ≤ … ≤ u_m.",
          "U is a non-decreasing sequence of m+1 reals u_0 <= ... <= u_m.",
          "each knot vector of Def. 7-9 has m+1 knots, non-decreasing", check_knot_vectors),
    _Spec("claim[Def.2].span", "Def. 2; eq. (1); list of symbols",
          "polootevřený interval ⟨u_i, u_{i+1}⟩ nazýváme i-tou uzlovou roztečí (Def. 2) … N_{i,0}(u) = 1, "
          "u ∈ ⟨u_i, u_{i+1}⟩ (1) … ⟨a, b⟩ uzavřený interval; ⟨u_i, u_{i+1}⟩ i-tá uzlová rozteč (list of symbols)",
          "the half-open interval ⟨u_i, u_{i+1}⟩ is the i-th knot span; N_{i,0} = 1 on it; the list of symbols "
          "reads ⟨a, b⟩ as a closed interval and ⟨u_i, u_{i+1}⟩ as the i-th knot span.",
          "the knot span ⟨u_i, u_{i+1}⟩ of (1) is half-open, in a notation the thesis defines as closed",
          check_span_notation),
    _Spec("claim[Note 1].partition", "Note 1 (after Def. 5)",
          "… díky vlastnosti Σ_{i=0}^n N_{i,p}(u) = 1 pro ∀u ∈ ⟨0, 1⟩.",
          "… thanks to the property Σ_{i=0}^n N_{i,p}(u) = 1 for all u in ⟨0, 1⟩.",
          "the basis functions N_{i,p} sum to 1 on ⟨0, 1⟩", check_partition),
    _Spec("claim[Note 1].equal-weights", "Note 1 (after Def. 5); 1.2; 2.3",
          "U vzorce (3) si můžeme všimnout, že pokud budou všechny váhy w_i jednotkové nebo stejné, dostaneme "
          "vzorec (2) … U B-spline křivek jsou všechny váhy jednotkové nebo stejné.",
          "In (3), if all weights w_i are 1 or equal, we get formula (2) … In B-spline curves all weights are 1 "
          "or equal.",
          "with equal weights R_{i,p} = N_{i,p}: the curve is a B-spline curve", check_equal_weights),
    _Spec("claim[Def.6].eq5-index", "Def. 6, eq. (5)",
          "C(h_i) = Σ_{i=0}^n R_{i,p}(h_i) P_i = Q_i, i = 0, …, n",
          "C(h_i) = Σ_{i=0}^n R_{i,p}(h_i) P_i = Q_i for i = 0..n: the sum runs over the row index i itself.",
          "row i of the system: the sum over i of R_{i,p}(h_i)·P_i equals Q_i", check_eq5_index),
    _Spec("claim[Def.4,6,13].weights", "Def. 4; Def. 6; Def. 13",
          "posloupnost nezáporných reálných čísel W (Def. 4) … Nechť jsou dále známy kladné váhy W (Def. 6) … "
          "w_i = sqrt(|Q_i T|), i = 0, …, n (Def. 13)",
          "the weights are non-negative (Def. 4), the curve needs positive weights (Def. 6), and Def. 13 gives "
          "w_i = sqrt(|Q_i T|).",
          "Def. 13 gives the positive weights Def. 6 requires", check_positive_weights),
    _Spec("claim[1.2].dependence", "1.2, paragraph 2; 2.1.1; 2.1.2; 2.1.3; 2.2.1",
          "dvě metody závislé na definičních bodech (těživová, dostředivá) a jedna metoda nezávislá na "
          "definičních bodech (uniformní) … uzlový vektor, který například může být závislý na definičních bodech "
          "(těžišťový) nebo na vektoru parametrizace (průměrový) … Uniformní uzlový vektor není závislý na "
          "hodnotách vektoru parametrizace ani na definičních bodech.",
          "two parametrizations depend on the data points (chord, centripetal), one does not (uniform); the knot "
          "vector depends on the points (centroid) or on H (averaging); the uniform one on neither.",
          "which of H and U depend on the points and on H", check_dependencies),
    _Spec("claim[1.2].segments", "1.2, paragraph 2; 3.6, eqs. (20)-(21)",
          "Uzlový vektor nám určí počet segmentů křivky.",
          "The knot vector determines the number of segments of the curve.",
          "the curve has one segment per nonempty knot span", check_segment_count),
    _Spec("claim[1.2].tridiagonal", "1.2, paragraph 4",
          "Levá matice soustavy je dána funkčními hodnotami racionálních bázových funkcí v jednotlivých "
          "parametrech h_i. Z algebraického hlediska nám vznikne třídiagonální matice.",
          "The left matrix of the system is given by the values of the rational basis functions at the "
          "parameters h_i. Algebraically, we obtain a tridiagonal matrix.",
          "the matrix R(H) of the system (5) is tridiagonal: nonzero only where |i - j| <= 1", check_tridiagonal),
    _Spec("claim[2.1.1].spans", "2.1.1",
          "Jeho uzlové rozteče jsou všechny stejné délky, proto se uzlový vektor nazývá uniformní.",
          "Its knot spans all have the same length, hence the name uniform.",
          "all knot spans of the uniform knot vector have the same length", check_equal_spans),
    _Spec("claim[Def.7-9].m", "Def. 7, eq. (6); Def. 8, eq. (7); Def. 9, eq. (9)",
          "kde m=n+p+1 je počet uzlových roztečí.",
          "where m = n+p+1 is the number of knot spans.",
          "m = n+p+1 is the number of knot spans", check_span_count),
    _Spec("claim[Def.7-9].clamped", "2.1.2; Def. 7-9, eqs. (6), (7), (9)",
          "Krajní uzly zůstávají nezměněny … u_i = 0, i = 0, …, p … u_i = 1, i = m-p, …, m",
          "The end knots stay unchanged: u_i = 0 for i = 0..p and u_i = 1 for i = m-p..m.",
          "every knot vector is clamped: exactly p+1 knots 0 and p+1 knots 1", check_clamped_ends),
    _Spec("claim[2.2].steps", "2.2.1; 2.2.2",
          "Vektor parametrizace se nazývá uniformní, protože vzdálenosti hodnot parametru jsou stejné. … Parametry "
          "jsou závislé na geometrii definičního polygonu, přesněji na délkách ramen tohoto polygonu.",
          "The uniform H has equal steps; the chord-length parameters depend on the leg lengths of the polygon.",
          "the steps of H are equal (uniform) or proportional to the legs (chord; their roots, centripetal)",
          check_parameter_steps),
    _Spec("claim[2.3].weight", "2.3",
          "Se zvyšováním váhy w_i se příslušný řídicí bod P_i přibližuje k definičnímu bodu Q_i. Tento efekt "
          "platí u interpolační NURBS křivky.",
          "As the weight w_i grows, the control point P_i approaches the data point Q_i (for the interpolating "
          "NURBS curve).",
          "P_i approaches Q_i as w_i grows", check_weight_increase),
    _Spec("claim[3.3].lists", "3.3",
          "N_{0,0} … N_{11,0}; N_{0,1} … N_{10,1}; N_{0,2} … N_{9,2}; N_{0,3} … N_{8,3}. Funkce jsou pouze "
          "jednotkové nebo nulové … mají lineární průběh … vyjádřeny kvadratickými polynomy … Funkce jsou "
          "polynomy 3. stupně",
          "the lists of N_{i,k}, k = 0..3; the degree-0 functions are 1 or 0, the degree-1 ones linear, the "
          "degree-2 ones quadratic, the degree-3 ones cubic polynomials.",
          "3.3 lists N_{i,k} for i = 0..m-k-1, each nonzero piece of degree k", check_basis_lists),
    _Spec("claim[3.4].T-sum", "3.4, eq. (13) evaluated",
          "T = 1/9 Σ_{i=0}^8 Q_i = 1/9 (" + T_SUM + ") ≐ [7, 28; 3, 33]",
          "T is one ninth of the sum of the nine data points, listed term by term.",
          "the terms listed in the sum are Q_0..Q_8", check_t_sum),
    _Spec("claim[3.5].rows", "3.5, after the matrix form of (5)",
          "Levá matice soustavy obsahuje v řádcích racionální bázové funkce 3. stupně jednotlivých segmentů křivky "
          "R_{0,3} až po R_{8,3}. V i-tém řádku dosadíme do těchto funkcí hodnotu parametru h_i.",
          "The left matrix holds in its rows the rational basis functions of degree 3 of the individual segments "
          "of the curve, R_{0,3} to R_{8,3}; row i takes them at h_i.",
          "R_{0,3}..R_{8,3} are the functions of the curve's individual segments", check_segments),
    _Spec("claim[3.5].right-hand-side", "3.5, the three systems",
          "Pravá matice je určena z definičních bodů Q_0 až Q_8. Neznámý vektor soustavy představuje hledané "
          "řídicí body P_0 až P_8. … (" + RIGHT_HAND_SIDE + ")",
          "The right-hand side is made of the data points Q_0..Q_8, the unknowns are the control points P_0..P_8.",
          "the printed right-hand sides list Q_0..Q_8", check_right_hand_side),
    _Spec("claim[3.5].P0-P8", "3.5, after the three systems (Table 1)",
          "Můžeme si všimnout, že řídicí body P_0 a P_8 jsou totožné s definičními body Q_0 a Q_8. Tento výsledek "
          "jsme získali, protože se zabýváme ukotvenými křivkami.",
          "The control points P_0 and P_8 coincide with the data points Q_0 and Q_8, because the curves are "
          "clamped.",
          "P_0 = Q_0 and P_8 = Q_8 for all three parametrizations", check_clamped_points),
    _Spec("claim[3.6].eq19", "3.6, eq. (19)",
          "C(u) = Σ_{i=0}^8 R_{i,3}(u)P_i = " + EQ19_TERMS,
          "C(u) is the sum of R_{i,3}(u)P_i, i = 0..8, written out term by term.",
          "the terms written out are those of i = 0..8", check_eq19),
)


@lru_cache(maxsize=1)
def prose_claims() -> tuple[ProseClaim, ...]:
    """Every transcribed claim, checked against the construction (cached)."""
    out = []
    for spec in _SPECS:
        verdict, holds, notes = spec.check()
        if verdict not in CLAIM_VERDICTS:
            raise SymnurbsError(f"unknown verdict {verdict!r} for {spec.id}")
        out.append(ProseClaim(spec.id, spec.place, spec.quote, spec.gloss, spec.claim, verdict, holds, tuple(notes)))
    return tuple(out)


# -- Markdown (the errata report includes these sections) -------------------------------


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def claim_totals(claims) -> dict[str, int]:
    """How many claims have each verdict (counted from the claims)."""
    return {v: sum(1 for c in claims if c.verdict == v) for v in CLAIM_VERDICTS}


def markdown_errata(claims) -> list[str]:
    """The errata among the claims: what the thesis claims and what holds."""
    errata = [c for c in claims if c.verdict == ERRATUM]
    out = [f"## Errata in the statements ({len(errata)} claims)", "",
           "Statements of chapters 1–3 beyond their numbers and formulas (the structure of a matrix, the terms "
           "listed in a sum, what a definition says) that the construction contradicts.", "",
           "| # | place | id | the thesis says | it claims | what holds |", "|---:|---|---|---|---|---|"]
    for k, c in enumerate(errata, 1):
        why = c.holds + ("; " + "; ".join(c.notes) if c.notes else "")
        out.append(f"| {k} | {_cell(c.place)} | `{c.id}` | „{_cell(c.quote)}“ | {_cell(c.claim)} | {_cell(why)} |")
    return out


def markdown_claims(claims) -> list[str]:
    """Every claim with its quote, gloss, verdict and what symnurbs computes."""
    out = ["## Statements of chapters 1–3", "",
           "Each statement as the thesis prints it (Czech), in English, and what symnurbs computes for the thesis "
           "example. *holds with a qualification*: true as meant, with an exception the text does not make.", "",
           "| id | place | the thesis says | in English | verdict | what holds |", "|---|---|---|---|---|---|"]
    for c in claims:
        why = c.holds + ("; " + "; ".join(c.notes) if c.notes else "")
        out.append(f"| `{c.id}` | {_cell(c.place)} | „{_cell(c.quote)}“ | {_cell(c.gloss)} | {c.verdict} | "
                   f"{_cell(why)} |")
    return out
