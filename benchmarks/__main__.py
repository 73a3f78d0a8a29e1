"""``python -m benchmarks [--tiny] [--repeat N] [--only 1,4] [--profile CASE]``"""

from __future__ import annotations

import argparse
import sys

from .cases import CASES, FULL, TINY
from .harness import machine, table


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    parser.add_argument("--tiny", action="store_true", help="toy sizes (a smoke test; the times mean nothing)")
    parser.add_argument("--repeat", type=int, default=3, help="rounds per case; medians are reported (default 3)")
    parser.add_argument("--only", default="", help="comma-separated case numbers, e.g. 1,4")
    parser.add_argument("--profile", metavar="CASE", type=int, help="profile one case (pyinstrument if installed, else cProfile)")
    args = parser.parse_args(argv)
    sizes = TINY if args.tiny else FULL
    chosen = [CASES[int(k) - 1] for k in args.only.split(",") if k] or list(CASES)
    if args.profile:
        return _profile(CASES[args.profile - 1], sizes)
    info = machine()
    print("machine: " + ", ".join(f"{k} {v}" for k, v in info.items()), flush=True)
    results = []
    for case in chosen:
        print(f"running {case.__name__} ...", file=sys.stderr, flush=True)
        results.extend(case(sizes, args.repeat))
    print(table(results))
    print("\nAll interpolations: degree 3, uniform parameters, uniform knots, centroid weights unless 'unit w'.")
    print("ratio: the peer's median time over symnurbs's (alternating runs); case 4 compares symnurbs with itself.")
    return 0


def _profile(case, sizes) -> int:
    try:
        from pyinstrument import Profiler
    except ImportError:
        import cProfile
        import pstats

        profiler = cProfile.Profile()
        profiler.runcall(case, sizes, 1)
        pstats.Stats(profiler).sort_stats("cumulative").print_stats(30)
        return 0
    profiler = Profiler()
    profiler.start()
    case(sizes, 1)
    profiler.stop()
    print(profiler.output_text(unicode=True, color=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
