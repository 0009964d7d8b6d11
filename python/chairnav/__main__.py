"""``python -m chairnav``: the same command line as the ``chairnav`` script."""

import sys

from .cli import main

sys.exit(main())
