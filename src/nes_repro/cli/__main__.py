"""``python -m nes_repro.cli`` = ``nes-repro``."""

import sys

from nes_repro.cli.main import main

sys.exit(main())
