"""``symnurbs check``: compare a claimed number or formula with the exact one.

    symnurbs check ID [CLAIM] [--decimals K] [--data FILE] [--degree P] [--param M]
                   [--knots M] [--weights M] [--format text|json] [--no-explain]
    symnurbs check --list [--data FILE ...]
    symnurbs check 'N[1,2]' '6u-27/2u^2 on [0,1/3); 1/2(3u-2)^2 on [1/3,2/3); 0 on [2/3,1]'
                   [--knots u_0,...,u_m --degree P]

A whole function (N[i,k], R[i,p], x(u), y(u) without @span) takes a claim of pieces
``FORMULA on INTERVAL`` separated by ';' (or a LaTeX cases environment); each piece
gets a verdict on the spans its interval covers, and the exit status is 0 only when
every piece is exact (or correctly rounded).

Without CLAIM it shows the exact quantity.  The construction is the thesis
example unless ``--data`` gives a CSV or JSON file of points.  A claim may start
with a minus sign (``symnurbs check 'N[4,2]@[1/3,1/2]' '-36u^2+30u-11/2'``); after
``--`` or as ``--claim=TEXT`` works too.  Exit
status: 0 when the claim is exact or correctly rounded, 1 when it is a
last-digit slip or wrong, 2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import sys

from ..checking.verify import (
    EXACT,
    ROUNDED,
    Construction,
    check,
    quantity,
    quantity_ids,
)
from ..checking.pieces import KnotsOnly, check_function, is_whole_function_id, knots_only_ids, whole_function
from ..errors import InputError
from .args import int_in_range
from .explain import add_construction_options, construction_of

__all__ = ["add_parser", "claim_arguments"]


_DECIMALS = int_in_range("decimals", 0, 100)


def add_parser(commands) -> None:
    p = commands.add_parser(
        "check",
        help="check a claimed number or formula (N_{i,k}, R_{i,p}, h_i, u_i, w_i, T, a matrix entry, ...)",
        description="Compare a claimed number or formula with the exact value of a named quantity. "
        "Ids: Q[i].x H[param][i] U[i] T.x w[i] w[i].formula N[i,k]@[a,b] R[i,p]@[a,b] "
        "matrix[param][row][column] P[param][i].x x(u)@[a,b] x(u)@[a,b].u^k (see symnurbs.verify). "
        "A wrong claim is diagnosed where a typical slip reproduces it: in a basis function (a sign, a span, "
        "a knot difference), in a sum of H, U, T or w (a term left out, the wrong window, a chord for a "
        "centripetal root, the centroid of the wrong points). Values are written exact, with ≈ before a "
        "decimal that is not the value (docs/notation.md).",
    )
    p.add_argument("id", nargs="?", help="quantity id, e.g. 'N[4,2]@[1/3,1/2]' or 'w[8]'")
    p.add_argument("claim", nargs="?", help="claimed value or formula, e.g. '2(3u-1)^2' or '2,21'")
    p.add_argument("--claim", dest="claim_option", metavar="TEXT",
                   help="the claim as an option (a claim may also start with '-' as the second argument)")
    p.add_argument("--decimals", type=_DECIMALS, default=None,
                   help="decimals of the context when trailing zeros were dropped (1,3 printed for 1,30)")
    add_construction_options(p, "then, without --data, only N[i,k] is defined")
    p.add_argument("--format", choices=("text", "json"), default="text", help="output format (default text)")
    p.add_argument("--no-explain", action="store_true",
                   help="do not recompute with rounded intermediates when a printed number is wrong")
    p.add_argument("--list", action="store_true", help="list the quantity ids of the construction")
    # where claim_arguments puts a positional claim that starts with '-'
    p.add_argument(_POSITIONAL_CLAIM, dest="claim", help=argparse.SUPPRESS)
    p.set_defaults(run=_run)
    global _OPTIONS
    _OPTIONS = {s: action.nargs != 0 for action in p._actions for s in action.option_strings}


_POSITIONAL_CLAIM = "--positional-claim"

#: The check subcommand's option strings, each mapped to whether it takes a value
#: (filled in by :func:`add_parser`).
_OPTIONS: dict[str, bool] = {}


def claim_arguments(tokens: list[str]) -> list[str]:
    """The arguments after ``check`` with a claim that starts with ``-`` made
    unambiguous for argparse, which would take ``-36u^2+30u-11/2`` for an option:
    the first positional token after the id, when it starts with ``-`` and is not
    an option of ``check``, is passed as the positional claim (a hidden option), and
    ``--claim TOKEN`` becomes ``--claim=TOKEN``.  Everything after ``--`` is left
    alone."""
    out = []
    positionals = 0
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if token == "--":
            out.extend(tokens[i:])
            break
        if token == "--claim" and i + 1 < len(tokens) and tokens[i + 1].startswith("-"):
            out.append(f"--claim={tokens[i + 1]}")
            i += 2
            continue
        if token.startswith("-") and len(token) > 1:
            option = token.split("=", 1)[0]
            known = _option(option)
            if known is not None or token.startswith("--") or positionals != 1:
                out.append(token)
                if known and "=" not in token and i + 1 < len(tokens):
                    out.append(tokens[i + 1])
                    i += 1
            else:  # the claim, after the id
                out.append(f"{_POSITIONAL_CLAIM}={token}")
                positionals += 1
        else:
            out.append(token)
            positionals += 1
        i += 1
    return out


def _option(text: str) -> bool | None:
    """Whether the option ``text`` (or the one long option it abbreviates) takes a
    value; ``None`` when it names no option of ``check``."""
    if text in _OPTIONS:
        return _OPTIONS[text]
    matches = [s for s in _OPTIONS if text.startswith("--") and s.startswith(text)]
    return _OPTIONS[matches[0]] if len(matches) == 1 else None


def _construction(args) -> Construction:
    return construction_of(args)


def _run(args) -> int:
    construction = _construction(args)
    if args.list:
        ids = knots_only_ids(construction) if isinstance(construction, KnotsOnly) else quantity_ids(construction)
        sys.stdout.write("\n".join(ids) + "\n")
        return 0
    if args.id is None:
        raise InputError("give a quantity id such as 'N[4,2]@[1/3,1/2]', or --list to see them all")
    claim = args.claim_option if args.claim_option is not None else args.claim
    if args.claim_option is not None and args.claim is not None:
        raise InputError(f"two claims given: {args.claim!r} and --claim={args.claim_option!r}")
    if is_whole_function_id(args.id):
        return _whole_function(args, construction, claim)
    if claim is None:
        return _show(args, construction)
    result = check(args.id, claim, construction=construction, decimals=args.decimals,
                   alternatives=() if args.no_explain else None, diagnosis=True)
    return _report(result, args.format)


def _report(result, fmt: str) -> int:
    """Write a verdict (a check or a whole-function check) and give the exit status:
    0 for exact or correctly rounded, 1 otherwise."""
    if fmt == "json":
        json.dump(result.to_dict(), sys.stdout, indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(str(result) + "\n")
    return 0 if result.verdict in (EXACT, ROUNDED) else 1


def _whole_function(args, construction, claim) -> int:
    """A claim about a whole function (pieces with intervals), or its exact form."""
    if claim is None:
        description, form = whole_function(args.id, construction)
        if args.format == "json":
            json.dump({"id": args.id, "quantity": description, "exact": form, "value": form}, sys.stdout,
                      indent=1, ensure_ascii=False)
            sys.stdout.write("\n")
        else:
            sys.stdout.write(f"{args.id}: {description}\n  {form}\n")
        return 0
    result = check_function(args.id, claim, construction=construction, decimals=args.decimals)
    return _report(result, args.format)


def _show(args, construction: Construction) -> int:
    """The exact quantity, for an id without a claim: a rational as it is, an
    irrational value exact (where short) with its decimal beside it, ≈ marking a
    decimal that is not the value."""
    q = quantity(args.id, construction)
    exact, value = q.short_exact(len(construction.points)), q.value_text(len(construction.points))
    if args.format == "json":
        json.dump({"id": q.id, "quantity": q.description, "exact": exact, "value": value}, sys.stdout,
                  indent=1, ensure_ascii=False)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(f"{q.id}: {q.description}\n  {value}\n")
    return 0
