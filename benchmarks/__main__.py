"""``python -m benchmarks [--tiny] [--repeat N] [--only 1,4] [--profile CASE] [--write-readme]``"""

from __future__ import annotations

import argparse
import datetime
import sys
import time

from . import readme
from .cases import CASES, FULL, TINY
from .harness import machine, table

FOOTER = (
    "Degree 3 everywhere; uniform parameters, uniform knots and centroid weights unless the row says otherwise.\n"
    "ratio: the peer's median time over symnurbs's (alternating runs); cases 4, 10 and 12 compare symnurbs "
    "with itself at two sizes, each size of cases 10 and 12 in a process of its own."
)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__)
    parser.add_argument("--tiny", action="store_true", help="toy sizes (a smoke test; the times mean nothing)")
    parser.add_argument("--repeat", type=int, default=3, help="rounds per case; medians are reported (default 3)")
    parser.add_argument("--only", default="", help="comma-separated case numbers, e.g. 1,4")
    parser.add_argument("--profile", metavar="CASE", type=int, help="profile one case (pyinstrument if installed, else cProfile)")
    parser.add_argument("--write-readme", action="store_true",
                        help="rewrite the table in docs/performance.md between its benchmark markers (full runs only)")
    args = parser.parse_args(argv)
    if args.write_readme and (args.tiny or args.only or args.profile):
        parser.error("--write-readme needs the full run: no --tiny, --only or --profile")
    sizes = TINY if args.tiny else FULL
    chosen = [CASES[int(k) - 1] for k in args.only.split(",") if k] or list(CASES)
    if args.profile:
        return _profile(CASES[args.profile - 1], sizes)
    if args.write_readme:
        readme.replace_between(readme.README.read_text(encoding="utf-8"), "")  # markers there before hours of work
    info = machine()
    print("machine: " + ", ".join(f"{k} {v}" for k, v in info.items()), flush=True)
    start = time.perf_counter()
    results = []
    for case in chosen:
        print(f"running {case.__name__} ...", file=sys.stderr, flush=True)
        results.extend(case(sizes, args.repeat))
    text = table(results)
    print(text)
    print("\n" + FOOTER)
    if args.write_readme:
        minutes = (time.perf_counter() - start) / 60
        today = datetime.date.today().isoformat()
        readme.write(readme.block(info, text, FOOTER, today, minutes))
        print(f"\nwrote the table to {readme.README}", file=sys.stderr)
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
