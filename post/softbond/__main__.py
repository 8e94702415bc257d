"""python3 -m softbond: the toolkit's command line (softbond.cli)."""

import sys

from softbond.cli import main

sys.exit(main())
