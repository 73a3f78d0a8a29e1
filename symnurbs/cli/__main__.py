"""``python -m symnurbs.cli``: the same as the ``symnurbs`` command."""

import sys

from .program import main

sys.exit(main())
