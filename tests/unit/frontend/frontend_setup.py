"""A library built from source text and the objects `frontend.flatten.flatten` builds for
one flattening (lookup scope, structural evaluator, instance context), for the unit tests
of lookup and instances."""

from __future__ import annotations

from pymodelica_lite.frontend.instance import ClassInstance, InstanceContext
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.frontend.modifiers import EMPTY
from pymodelica_lite.frontend.parse_cache import ParseCache
from pymodelica_lite.frontend.scope import LookupScope, resolve_global
from pymodelica_lite.frontend.structural import StructuralEvaluator


class FrontEndSetup:
    """`source` (a package in one file, P.mo) in a library of its own."""

    def __init__(self, source: str) -> None:
        self.library = Library((), ParseCache(None))
        self.library.add_source(source, "P.mo")
        self.scope = LookupScope(self.library)
        self.ctx = InstanceContext(self.scope, StructuralEvaluator(self.scope))

    def instance(self, name: str) -> ClassInstance:
        ref = resolve_global(tuple(name.split(".")), self.scope, None)
        return ClassInstance.create(ref, EMPTY, path="", owner=None, ctx=self.ctx)
