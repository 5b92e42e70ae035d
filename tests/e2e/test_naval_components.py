"""NavalArchitecture Level 4: each law against its published form at fixed operating points.

Truth: the ITTC-1957 line 0.075/(log10 Re - 2)^2; the exact surface of a sphere and of a prolate
spheroid (Thomsen's formula is within 1.061 % of it); the cap volume of an ellipsoid at half and
full immersion (2/3 and 4/3 pi a b c) and, in between, a numerical integral of its sections; the
Wageningen B-series polynomials evaluated term by term from Oosterveld and van Oossanen's table
(the library collapses them to cubics in J); the PV curve of each panel record through its own
Isc, Voc and maximum power point; the DC motor's steady torque-speed line; the open-water
efficiency of every propeller record below 1 over its J range."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

import pymodelica_lite as pml

pytestmark = pytest.mark.slow   # each test compiles and simulates a model of the library

F = "NavalArchitecture.Functions"

LAWS = f"""
model NavalLaws
  parameter Real cf[4] = {{{F}.ittc57(1e5), {F}.ittc57(1e6), {F}.ittc57(1e7), {F}.ittc57(1e8)}};
  parameter Real cf_rest = {F}.ittc57(0);
  parameter Real sphere = {F}.thomsenEllipsoidArea(1.5, 1.5, 1.5);
  parameter Real prolate = {F}.thomsenEllipsoidArea(3, 1, 1);
  parameter Real prolate16 = {F}.thomsenEllipsoidArea(3, 1, 1, 1.6);
  parameter Real oblate = {F}.thomsenEllipsoidArea(2, 2, 0.5);
  parameter Real capHalf = {F}.ellipsoidCapVolume(1, 0.12, 0.2, 0.2);
  parameter Real capFull = {F}.ellipsoidCapVolume(1, 0.12, 0.2, 0.4);
  parameter Real capOver = {F}.ellipsoidCapVolume(1, 0.12, 0.2, 0.5);
  parameter Real capNone = {F}.ellipsoidCapVolume(1, 0.12, 0.2, -0.1);
  parameter Real capQuarter = {F}.ellipsoidCapVolume(1, 0.12, 0.2, 0.1);
  parameter Real awpHalf = {F}.ellipsoidWaterplaneArea(1, 0.12, 0.2, 0.2);
  parameter Real kt[5] = {F}.wageningenKT(0.8, 0.5, 3);
  parameter Real kq[5] = {F}.wageningenKQ(0.8, 0.5, 3);
  parameter Real kt4[5] = {F}.wageningenKT(1.2, 0.85, 5);
  parameter Real kq4[5] = {F}.wageningenKQ(1.2, 0.85, 5);
  parameter Real poly = {F}.polynomial({{1, 2, 3, 4, 5}}, 0.5);
  annotation(experiment(StopTime = 1));
end NavalLaws;
"""

# Oosterveld and van Oossanen (1975), Table 1 (Reynolds number 2e6): (C, s, t, u, v) with
# K = sum C J^s (P/D)^t (AE/A0)^u Z^v -- evaluated here term by term, as published.
KT_TABLE = [
    (0.00880496, 0, 0, 0, 0), (-0.204554, 1, 0, 0, 0), (0.166351, 0, 1, 0, 0),
    (0.158114, 0, 2, 0, 0), (-0.147581, 2, 0, 1, 0), (-0.481497, 1, 1, 1, 0),
    (0.415437, 0, 2, 1, 0), (0.0144043, 0, 0, 0, 1), (-0.0530054, 2, 0, 0, 1),
    (0.0143481, 0, 1, 0, 1), (0.0606826, 1, 1, 0, 1), (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1), (-0.133698, 0, 3, 0, 0), (0.00638407, 0, 6, 0, 0),
    (-0.00132718, 2, 6, 0, 0), (0.168496, 3, 0, 1, 0), (-0.0507214, 0, 0, 2, 0),
    (0.0854559, 2, 0, 2, 0), (-0.0504475, 3, 0, 2, 0), (0.010465, 1, 6, 2, 0),
    (-0.00648272, 2, 6, 2, 0), (-0.00841728, 0, 3, 0, 1), (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1), (-0.0317791, 0, 3, 1, 1), (0.018604, 1, 0, 2, 1),
    (-0.00410798, 0, 2, 2, 1), (-0.000606848, 0, 0, 0, 2), (-0.0049819, 1, 0, 0, 2),
    (0.0025983, 2, 0, 0, 2), (-0.000560528, 3, 0, 0, 2), (-0.00163652, 1, 2, 0, 2),
    (-0.000328787, 1, 6, 0, 2), (0.000116502, 2, 6, 0, 2), (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2), (0.0000565229, 3, 6, 1, 2), (-0.00146564, 0, 3, 2, 2)]
KQ_TABLE = [
    (0.00379368, 0, 0, 0, 0), (0.00886523, 2, 0, 0, 0), (-0.032241, 1, 1, 0, 0),
    (0.00344778, 0, 2, 0, 0), (-0.0408811, 0, 1, 1, 0), (-0.108009, 1, 1, 1, 0),
    (-0.0885381, 2, 1, 1, 0), (0.188561, 0, 2, 1, 0), (-0.00370871, 1, 0, 0, 1),
    (0.00513696, 0, 1, 0, 1), (0.0209449, 1, 1, 0, 1), (0.00474319, 2, 1, 0, 1),
    (-0.00723408, 2, 0, 1, 1), (0.00438388, 1, 1, 1, 1), (-0.0269403, 0, 2, 1, 1),
    (0.0558082, 3, 0, 1, 0), (0.0161886, 0, 3, 1, 0), (0.00318086, 1, 3, 1, 0),
    (0.015896, 0, 0, 2, 0), (0.0471729, 1, 0, 2, 0), (0.0196283, 3, 0, 2, 0),
    (-0.0502782, 0, 1, 2, 0), (-0.030055, 3, 1, 2, 0), (0.0417122, 2, 2, 2, 0),
    (-0.0397722, 0, 3, 2, 0), (-0.00350024, 0, 6, 2, 0), (-0.0106854, 3, 0, 0, 1),
    (0.00110903, 3, 3, 0, 1), (-0.000313912, 0, 6, 0, 1), (0.0035985, 3, 0, 1, 1),
    (-0.00142121, 0, 6, 1, 1), (-0.00383637, 1, 0, 2, 1), (0.0126803, 0, 2, 2, 1),
    (-0.00318278, 2, 3, 2, 1), (0.00334268, 0, 6, 2, 1), (-0.00183491, 1, 1, 0, 2),
    (0.000112451, 3, 2, 0, 2), (-0.0000297228, 3, 6, 0, 2), (0.000269551, 1, 0, 1, 2),
    (0.00083265, 2, 0, 1, 2), (0.00155334, 0, 2, 1, 2), (0.000302683, 0, 6, 1, 2),
    (-0.0001843, 0, 0, 2, 2), (-0.000425399, 0, 3, 2, 2), (0.0000869243, 3, 3, 2, 2),
    (-0.0004659, 0, 6, 2, 2), (0.0000554194, 1, 6, 2, 2)]


def b_series(table, J, PD, AE, Z):
    return sum(c * J**s * PD**t * AE**u * Z**v for c, s, t, u, v in table)


@pytest.fixture(scope="module")
def laws():
    res = pml.compile("NavalLaws", source=LAWS).simulate()
    return lambda name: float(res[name][-1])


@pytest.mark.parametrize("k,Re", [(1, 1e5), (2, 1e6), (3, 1e7), (4, 1e8)])
def test_ittc57_line(laws, k, Re):
    exact = 0.075 / (math.log10(Re) - 2) ** 2
    # the regularisation sqrt(Re^2 + Re_min^2), Re_min = 1e4, is about 1e-5 at Re = 1e6
    assert laws(f"cf[{k}]") == pytest.approx(exact, rel=2e-5 if Re >= 1e6 else 2e-3)


def test_ittc57_is_finite_at_rest(laws):
    # at V = 0 the regularised line takes its value at Re_min, not log10(0)
    assert laws("cf_rest") == pytest.approx(0.075 / (4 - 2) ** 2, rel=1e-12)


def test_thomsen_sphere_is_exact(laws):
    assert laws("sphere") == pytest.approx(4 * math.pi * 1.5**2, rel=1e-12)


def test_thomsen_prolate_and_oblate_spheroids_within_the_published_bound(laws):
    a, b = 3.0, 1.0
    e = math.sqrt(1 - b**2 / a**2)
    prolate = 2 * math.pi * b**2 * (1 + a / (b * e) * math.asin(e))
    assert abs(laws("prolate") / prolate - 1) < 0.01061
    # the paper's exponent 1.6 is a little worse, still about 1 %
    assert abs(laws("prolate16") / prolate - 1) < 0.012
    a, c = 2.0, 0.5
    e = math.sqrt(1 - c**2 / a**2)
    oblate = 2 * math.pi * a**2 * (1 + (1 - e**2) / e * math.atanh(e))
    assert abs(laws("oblate") / oblate - 1) < 0.01061


def test_cap_volume_at_half_and_full_immersion(laws):
    a, b, c = 1.0, 0.12, 0.2
    assert laws("capHalf") == pytest.approx(2 / 3 * math.pi * a * b * c, rel=1e-12)
    assert laws("capFull") == pytest.approx(4 / 3 * math.pi * a * b * c, rel=1e-12)
    assert laws("capOver") == pytest.approx(4 / 3 * math.pi * a * b * c, rel=1e-12)
    assert laws("capNone") == 0
    # between: the integral of the elliptic sections pi a b (1 - (z/c)^2)
    quarter, _ = integrate.quad(lambda z: math.pi * a * b * (1 - (z / c) ** 2), -c, -c + 0.1)
    assert laws("capQuarter") == pytest.approx(quarter, rel=1e-10)
    assert laws("awpHalf") == pytest.approx(math.pi * a * b, rel=1e-12)


@pytest.mark.parametrize("name,PD,AE,Z", [("", 0.8, 0.5, 3), ("4", 1.2, 0.85, 5)])
def test_wageningen_cubics_equal_the_published_table(laws, name, PD, AE, Z):
    for J in (0.0, 0.3, 0.6, 0.9):
        kt = sum(laws(f"kt{name}[{i + 1}]") * J**i for i in range(5))
        kq = sum(laws(f"kq{name}[{i + 1}]") * J**i for i in range(5))
        assert kt == pytest.approx(b_series(KT_TABLE, J, PD, AE, Z), rel=1e-12, abs=1e-14)
        assert kq == pytest.approx(b_series(KQ_TABLE, J, PD, AE, Z), rel=1e-12, abs=1e-14)
    assert laws(f"kt{name}[5]") == 0 and laws(f"kq{name}[5]") == 0


def test_horner_polynomial(laws):
    assert laws("poly") == pytest.approx(1 + 2 * 0.5 + 3 * 0.25 + 4 * 0.125 + 5 * 0.0625)


PROPS = ["B3_50_PD080_D65", "B3_50_PD100_D60", "B4_55_PD090_D60"]

PROP_RECORDS = "model PropRecords\n" + "".join(
    f"  NavalArchitecture.Components.Propellers.Records.{p} r{i};\n" for i, p in enumerate(PROPS)
) + "  annotation(experiment(StopTime = 1));\nend PropRecords;\n"


@pytest.mark.parametrize("i", range(len(PROPS)))
def test_open_water_efficiency_below_one_and_kt_ends_at_J_max(i):
    res = pml.compile("PropRecords", source=PROP_RECORDS).simulate()
    kt = [float(res[f"r{i}.kt[{k}]"][-1]) for k in range(1, 6)]
    kq = [float(res[f"r{i}.kq[{k}]"][-1]) for k in range(1, 6)]
    J_max = float(res[f"r{i}.J_max"][-1])
    J = np.linspace(0, J_max, 200)
    KT = np.polynomial.polynomial.polyval(J, kt)
    KQ = np.polynomial.polynomial.polyval(J, kq)
    eta0 = J * KT / (2 * np.pi * KQ)
    assert np.all(KQ > 0)
    assert np.all((eta0 >= 0) & (eta0 < 1))
    assert 0.5 < eta0.max() < 0.8  # a B-series propeller's best efficiency
    # J_max is where the thrust ends
    assert abs(np.polynomial.polynomial.polyval(J_max, kt)) < 0.01


PANEL = """
model PanelCurve
  inner PlanarMechanics.PlanarWorld planarWorld;
  parameter Real G = 1000;
  NavalArchitecture.Components.SolarPanels.{panel} panel;
  Modelica.Electrical.Analog.Sources.RampVoltage sweep(V = {Voc}, duration = 1);
  Modelica.Electrical.Analog.Basic.Ground ground;
  Modelica.Blocks.Sources.Constant irradiance(k = G);
  PlanarMechanics.Parts.Fixed fixed;
equation
  connect(sweep.p, panel.p);
  connect(sweep.n, panel.n);
  connect(sweep.n, ground.p);
  connect(irradiance.y, panel.G);
  connect(fixed.frame, panel.frame_a);
  annotation(experiment(StopTime = 1, Interval = 0.0005));
end PanelCurve;
"""


@pytest.mark.parametrize("panel,Isc,Voc,Vmp,Imp", [
    ("Poly125Panel", 2.58, 21.6, 17.4, 2.39),
    ("Mono215Panel", 3.62, 21.8, 18.6, 3.43),
])
def test_pv_curve_through_isc_voc_and_mpp_of_its_record(panel, Isc, Voc, Vmp, Imp):
    m = pml.compile("PanelCurve", source=PANEL.format(panel=panel, Voc=Voc))
    res = m.simulate()
    v, current = res["panel.v"], res["panel.I"]
    assert current[0] == pytest.approx(Isc, rel=1e-9)
    assert current[-1] == pytest.approx(0, abs=1e-9)
    assert np.interp(Vmp, v, current) == pytest.approx(Imp, rel=1e-3)
    p = v * current
    k = int(np.argmax(p))
    assert v[k] == pytest.approx(Vmp, abs=0.02)
    assert p[k] == pytest.approx(Vmp * Imp, rel=1e-4)
    # the efficiency at the MPP is the record's
    area = float(res["panel.data.A"][-1])
    assert p[k] / (1000 * area) == pytest.approx(float(res["panel.data.eta_ref"][-1]), rel=2e-3)
    # the panel's own slope dI/dV agrees with the curve's
    slope = (current[k + 5] - current[k - 5]) / (v[k + 5] - v[k - 5])
    assert res["panel.dIdV"][k] == pytest.approx(slope, rel=1e-2)
    # photo-current proportional to the irradiance
    res610 = m.simulate(parameters={"G": 610})
    assert res610["panel.I"][0] == pytest.approx(0.61 * Isc, rel=1e-3)


MOTOR = """
model MotorLine
  inner PlanarMechanics.PlanarWorld planarWorld;
  parameter Real V = 18;
  parameter Real tauL = 0.05;
  NavalArchitecture.Components.Motors.Speed700Motor motor;
  Modelica.Electrical.Analog.Sources.ConstantVoltage source(V = V);
  Modelica.Electrical.Analog.Basic.Ground ground;
  Modelica.Mechanics.Rotational.Sources.ConstantTorque load(tau_constant = -tauL);
  PlanarMechanics.Parts.Fixed fixed;
equation
  connect(source.p, motor.p);
  connect(source.n, motor.n);
  connect(source.n, ground.p);
  connect(motor.flange, load.flange);
  connect(fixed.frame, motor.frame_a);
  annotation(experiment(StopTime = 3));
end MotorLine;
"""


def test_dc_motor_torque_speed_line():
    m = pml.compile("MotorLine", source=MOTOR)
    R, k, d = 0.30, 0.013, 2.7e-6   # the Speed700 record
    for V, tauL in ((18, 0.0), (18, 0.05), (18, 0.1), (12, 0.05)):
        res = m.simulate(parameters={"V": V, "tauL": tauL})
        # steady state: k i = tauL + d w and V = k w + R i
        w = (V * k - R * tauL) / (k**2 + R * d)
        assert res["motor.w"][-1] == pytest.approx(w, rel=1e-5)
        assert res["motor.i"][-1] == pytest.approx((tauL + d * w) / k, rel=1e-5)
        # energy: electrical power = shaft power + copper and friction losses
        P_loss = R * res["motor.i"][-1] ** 2 + d * w**2
        assert res["motor.P_el"][-1] == pytest.approx(res["motor.P_shaft"][-1] + P_loss, rel=1e-6)


SLIDE = """
model Slide "a body on a prismatic joint along x, started by initial equations on the joint, and an RL loop left without an initial condition"
  inner PlanarMechanics.PlanarWorld planarWorld;
  PlanarMechanics.Parts.Fixed world;
  PlanarMechanics.Joints.Prismatic surge(r = {1, 0});
  PlanarMechanics.Parts.Body body(m = 1, I = 0.1);
  PlanarMechanics.Sensors.AbsoluteVelocity sensor;
  PlanarMechanics.Sources.WorldForce push;
  Modelica.Electrical.Analog.Basic.Inductor inductor(L = 1, i(start = 1));
  Modelica.Electrical.Analog.Basic.Resistor resistor(R = 1);
  Modelica.Electrical.Analog.Basic.Ground ground;
initial equation
  surge.s = 0;
  surge.v = 0;
equation
  connect(world.frame, surge.frame_a);
  connect(surge.frame_b, body.frame_a);
  connect(surge.frame_b, sensor.frame_a);
  connect(surge.frame_b, push.frame_b);
  push.force = {1 - sensor.v[1], 0, 0};
  connect(inductor.p, resistor.p);
  connect(inductor.n, ground.p);
  connect(resistor.n, ground.p);
  annotation(experiment(StopTime = 1));
end Slide;
"""


def test_initial_equations_on_a_prismatic_joint_without_state_select():
    """The inductor's current lacks an initial condition: it starts from its start value,
    not body.v[2] (a state structurally tied to surge.s by r0 = e0*s, fixed with it: the
    initial system was singular, R704, before the start values were chosen by structural
    rank)."""
    res = pml.compile("Slide", source=SLIDE).simulate()
    # v' = 1 - v from rest: v = 1 - exp(-t); the RL loop decays from its start value
    assert res["surge.v"][-1] == pytest.approx(1 - math.exp(-1), rel=1e-4)
    assert res["inductor.i"][-1] == pytest.approx(math.exp(-1), rel=1e-4)
