"""``python -m symnurbs`` (or ``python -m symnurbs.cli``): the same as the ``symnurbs`` command."""

import sys

from .cli import main

sys.exit(main())
