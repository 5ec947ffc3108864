"""`python -m hlslc.conform ARGS...` is `hlslc conform ARGS...`."""

import sys

from hlslc.cli import main  # an entry point, like `python -m hlslc`: the one boundary

sys.exit(main(["conform", *sys.argv[1:]]))
