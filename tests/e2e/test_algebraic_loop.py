"""A nonlinear algebraic loop: a single-diode photovoltaic cell feeding a resistor. The
current solves I = Iph - I0*(exp((V + I*Rs)/nVt) - 1) - (V + I*Rs)/Rsh with V = Rload*I;
the truth is scipy's brentq on the same scalar equation."""

from __future__ import annotations

import numpy as np
import pytest
from e2e_models import compile_model
from scipy.optimize import brentq

IPH0, I0, NVT, RS, RSH = 5.0, 1e-9, 0.0257*1.3, 0.01, 20.0


def _cell_current(iph: float, rload: float) -> float:
    def residual(i: float) -> float:
        vd = i*(rload + RS)
        return iph - I0*(np.exp(vd/NVT) - 1) - vd/RSH - i
    # residual(0) = iph > 0 and residual(iph) < 0: the root is bracketed
    return brentq(residual, 0.0, iph, xtol=1e-14, rtol=1e-14)


@pytest.mark.parametrize("rload", [0.12, 0.2])
def test_pv_cell_current_matches_scalar_root_solve(rload):
    m = compile_model("PVCell")
    r = m.simulate(stop_time=1, tolerance=1e-8, intervals=20, parameters={"Rload": rload})
    expected = np.array([_cell_current(IPH0*(0.2 + 0.8*t), rload) for t in r.time])
    np.testing.assert_allclose(r["I"], expected, rtol=1e-6)
    np.testing.assert_allclose(r["V"], rload*expected, rtol=1e-6)
    np.testing.assert_allclose(r["Vd"], (rload + RS)*expected, rtol=1e-6)
    if rload == 0.2:
        # the diode really conducts at the end: the loop is not nearly linear there
        assert I0*(np.exp(r["Vd"][-1]/NVT) - 1) > 0.2*r["Iph"][-1]
