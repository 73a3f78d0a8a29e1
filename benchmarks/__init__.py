"""Side-by-side benchmarks of symnurbs against its peers (issue #7).

``python -m benchmarks`` (or ``make bench``) runs every case with its peer in
one process, alternating the two, and prints the medians as a table together
with the machine it ran on.  ``python -m benchmarks --tiny`` runs the same
harness at toy sizes (the smoke test uses it); its timings mean nothing.
"""

from .harness import Result, alternate, machine, table

__all__ = ["Result", "alternate", "machine", "table"]
