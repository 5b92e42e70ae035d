"""Structural analysis on integer graphs: `FlatModel` incidence → index reduction → BLT.

Consumes an `IncidenceGraph` (equations and variables as indices, with derivative links; see
`graph`) and produces frozen results, one pass per module, each a pure function:

- `matching.match` — maximum bipartite matching equations → variables (Hopcroft & Karp 1973),
  and `matching.diagnose` — the over- and under-determined parts (Dulmage & Mendelsohn 1958);
- `pantelides.reduce_index` — which equations to differentiate, and the new derivative
  variables (Pantelides 1988);
- `dummy_derivatives.select_states` — static state selection by dummy derivatives, honouring
  `stateSelect` (Mattsson & Söderlind 1993);
- `blt.sort_blt` — block lower triangular order through strongly connected components
  (Tarjan 1972, via networkx).

Everything here is symbol-free: names and spans stay in side tables, and failures are the
index-level exceptions of `errors` (`StructurallySingular`, `StateSelectionError`), which the
caller names. Iterative throughout (no recursion), so 1e5-equation graphs are fine.
"""

from .errors import (
    SelectionFailure,
    SingularityTest,
    StateSelectionError,
    StructuralError,
    StructurallySingular,
)
from .graph import (
    Block,
    DummyLevel,
    IncidenceGraph,
    IndexReduction,
    Matching,
    StateSelect,
    StateSelection,
    Subsystem,
)

__all__ = [
    "Block",
    "DummyLevel",
    "IncidenceGraph",
    "IndexReduction",
    "Matching",
    "SelectionFailure",
    "SingularityTest",
    "StateSelect",
    "StateSelection",
    "StateSelectionError",
    "StructuralError",
    "StructurallySingular",
    "Subsystem",
]
