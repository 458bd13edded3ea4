"""`python -m engine.cli ...` is `teachbus ...` (how `teachbus run` starts its engine process:
`-m engine.cli.main` would run a module the package has imported already, and warn)."""

import sys

from engine.cli.main import main

sys.exit(main())
