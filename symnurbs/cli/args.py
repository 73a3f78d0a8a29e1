"""Argument types shared by the CLI's subcommands."""

from __future__ import annotations

import argparse
from typing import Callable

__all__ = ["int_in_range"]


def int_in_range(what: str, lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type: an integer from ``lo`` to ``hi``, with a message naming
    ``what`` and the value otherwise."""

    def parse(value: str) -> int:
        try:
            k = int(value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} must be an integer, got {value!r}") from None
        if not lo <= k <= hi:
            raise argparse.ArgumentTypeError(f"{what} must be between {lo} and {hi}, got {k}")
        return k

    return parse
