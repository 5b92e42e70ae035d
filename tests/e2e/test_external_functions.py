"""External functions (spec 12.9, issue 12): every form of the `external` clause loads; a
function of language "builtin" is the built-in it names; any other external function is
refused when a model calls it (F409, naming it), never when the library is loaded."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.errors import PmlError

SOURCE = """
package E
  function cFunction "declared, never called: loading it is no error"
    input Real x;
    output Real y;
  external "C" y = c_function(x) annotation(Library = "m");
  end cFunction;
  function fortran
    input Real x;
    output Real y;
  external "FORTRAN 77";
  end fortran;
  function mySin "the built-in of another name, with the arguments given"
    input Real u;
    output Real y;
  external "builtin" y = sin(u);
  end mySin;
  function exp "the built-in of the function's own name, arguments implied"
    input Real u;
    output Real y;
  external "builtin";
  end exp;
  model Builtins
    Real s = mySin(2*time);
    Real e = exp(-time);
  end Builtins;
  model CallsC
    Real y = cFunction(time);
  end CallsC;
end E;
"""


def test_builtin_external_functions_are_the_builtins():
    res = pml.compile("E.Builtins", source=SOURCE).simulate(stop_time=1, intervals=10)
    t = res["time"]
    np.testing.assert_allclose(res["s"], np.sin(2 * t), rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(res["e"], np.exp(-t), rtol=1e-6, atol=1e-9)


def test_an_external_c_function_is_refused_where_it_is_called():
    with pytest.raises(PmlError) as info:
        pml.compile("E.CallsC", source=SOURCE)
    d = info.value.diagnostics[0]
    assert d.code == "F409"
    assert "'E.cFunction' is the external C function 'c_function'" in d.message
    assert d.span.line == 6  # the external clause
