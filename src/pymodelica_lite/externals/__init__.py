"""The external C functions pml implements, keyed by C name (spec 12.9).

A Modelica function with `external "C" y = f(u1, u2)` calls the C function `f`; pml has no
C compiler in the loop, so the functions the libraries need are written here, in Python
(values known while flattening) and CasADi (values known only at run time), from their
documented behaviour. The front end (`frontend.externals`) looks a clause's C name up in
`EXTERNALS`: an unknown name is refused when the function is called (F409), never when a
library that declares it is loaded.

An entry (`ExternalFunction`) says how to run the function:
- `evaluate(*values)`: the result from Python values (numbers, strings, nested lists for
  arrays, external objects); used when every argument is known while flattening (the
  call is then folded to a literal) and for constructors, which must be.
- `symbolic(*args)`: the result as a CasADi SX from SX arguments (an array argument as
  one column, row-major); external objects are passed as themselves. Called by the back
  end (`backend.symbolic`) for calls that depend on variables.
- `objects`: the argument positions that are external objects (spec 12.9.7). In the flat
  model such an argument is the String literal of the object's flat name
  (`Lit("table.tableID")`); `FlatModel.external_objects` holds the objects by name.
- `constructor`: the function builds an external object (the constructor of a class that
  extends ExternalObject); its result is data (a frozen dataclass of tuples and floats),
  pickled with the compiled model, never a closure or a C handle. Destructors need no
  entry: an object is freed with the model.

Adding a function: write it in a module of this package and decorate it, e.g.

    @register("ModelicaStrings_length", evaluate=True)
    def _length(string: str) -> int:
        return len(string)

(`evaluate=True` makes the function itself the Python implementation; pass
`symbolic=...` for one that must run on variables). Then import the module at the end of
this file. Raise `ExternalError` with a message in the user's terms for bad arguments.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass


class ExternalError(Exception):
    """An external function refused its arguments (the caller adds the span: F414)."""

    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint


@dataclass(frozen=True, slots=True)
class ExternalFunction:
    """One implemented external C function (see the module docstring)."""

    name: str
    evaluate: Callable[..., object] | None = None
    symbolic: Callable[..., object] | None = None
    objects: tuple[int, ...] = ()
    constructor: bool = False


EXTERNALS: dict[str, ExternalFunction] = {}


def register(name: str, *, evaluate: bool | Callable | None = None,
             symbolic: Callable | None = None, objects: tuple[int, ...] = (),
             constructor: bool = False):
    """A decorator that registers the decorated function as the Python implementation of
    the C function `name` (with `evaluate=True`), or as its CasADi form (`symbolic=True`)."""

    def decorate(fn):
        old = EXTERNALS.get(name)
        ev = fn if evaluate is True else (evaluate or (old.evaluate if old else None))
        sym = fn if symbolic is True else (symbolic or (old.symbolic if old else None))
        EXTERNALS[name] = ExternalFunction(name, ev, sym, objects or (old.objects if old
                                                                      else ()),
                                           constructor or bool(old and old.constructor))
        return fn

    return decorate


def lookup(name: str) -> ExternalFunction | None:
    """The implementation of the C function `name`, or None."""
    return EXTERNALS.get(name)


from . import strings, tables  # noqa: E402,F401  (they register their functions)
