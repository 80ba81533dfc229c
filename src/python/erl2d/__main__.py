"""python3 -m erl2d ARGS...: the erl2d command line, in this process (same exit codes)."""
import sys

from . import main

sys.exit(main())
