"""`python -m pymodelica_lite` is `pml`."""

import sys

from .cli import main

sys.exit(main())
