"""`python -m hlslc` is the `hlslc` command."""

import sys

from hlslc.cli import main

sys.exit(main())
