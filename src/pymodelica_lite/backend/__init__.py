"""Back end: the DAE as CasADi expressions, compilation, integration, results (C6xx, R7xx)."""
