"""`python -m cgaprt.cli`: the `cgaprt` command."""

import sys

from .app import main

sys.exit(main())
