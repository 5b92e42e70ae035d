"""NavalArchitecture assembled: the paper's experiment (610 W/m2, steady state by 25 s) with the
two concepts, the MPPT variants, the jet, catamaran and wind boats, the energy audit, the
library check and the errors a user will make.

Truth: the paper's Table 2 within the issue's +-15 % where an energy-conserving model can reach
it (speed, draft, motor speed; thrust cannot: 111 N at 3.56 m/s is 395 W of thrust power from at
most 152 W of electrical power); the energy chain thrust <= shaft <= electrical <= solar at every
instant; the balance of the integrated powers (Joule, friction, gear losses, stored magnetic and
kinetic energy) to solver tolerance; Newton's law for the whole boat (thrust work = drag work +
kinetic energy of the sum of all the bodies' masses); the panels' maximum power point from the
single-diode law solved independently here."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import pymodelica_lite as pml

pytestmark = pytest.mark.slow

SIM = "NavalArchitecture.Simulations."
PAPER = {"Concept1": {"velocity_m_s": 3.56, "draft_m": 0.166, "motor_speed_rpm": 12900,
                      "thrust_N": 111},
         "Concept2": {"velocity_m_s": 3.53, "draft_m": 0.185, "motor_speed_rpm": 13300,
                      "thrust_N": 118}}
KEYS = ["panel_efficiency", "panel_area_m2", "panels_area_m2", "panels_mass_kg",
        "motor_speed_rpm", "thrust_N", "draft_m", "velocity_m_s", "P_solar_W", "P_electric_W",
        "P_shaft_W", "P_thrust_W"]

_runs: dict[str, tuple] = {}


def run(name: str, source: str | None = None):
    if name not in _runs:
        m = pml.compile(name if source else SIM + name, source=source)
        _runs[name] = (m, m.simulate())
    return _runs[name]


def at(res, key, t=25.0):
    return float(np.interp(t, res.time, res[key]))


def test_solar_boat_starts_at_rest_and_reaches_a_steady_state():
    m, res = run("SolarBoat")
    assert m.experiment.stop_time == 30
    for k in KEYS:
        assert np.all(np.isfinite(res[k])), k
    # at rest: no speed, no shaft speed, no current; the sun already shines
    for k in ("velocity_m_s", "motor_speed_rpm", "thrust_N", "P_electric_W"):
        assert res[k][0] == pytest.approx(0, abs=1e-12), k
    assert res["P_solar_W"][0] == pytest.approx(610 * 6 * 0.333)
    # steady by 25 s: speed, draft and motor speed change by less than 0.5 % up to 30 s
    for k in ("velocity_m_s", "draft_m", "motor_speed_rpm"):
        assert at(res, k, 30) == pytest.approx(at(res, k, 25), rel=5e-3), k


def test_the_bodies_are_rigidly_joined_to_one_set_of_states():
    m, res = run("SolarBoat")
    states = set(m.compiled.dae.x)
    # eleven bodies (six panels, motor, gearbox, propeller, hull, overhead) on the frame:
    # their positions are constrained to the two joint coordinates, none is a state
    bodies = sorted({n[:-len(".body.r[1]")] for n in res.names
                     if n.endswith(".body.r[1]") and not n.startswith("der(")})
    assert len(bodies) == 11, bodies
    assert not any(".body." in s for s in states), states
    assert {"surge.s", "surge.v", "heave.s", "heave.v"} <= states
    for b in bodies:
        r = [float(res[f"{b}.mount.r[{k}]"][-1]) for k in (1, 2)]
        np.testing.assert_allclose(res[f"{b}.body.r[1]"], res["surge.s"] + r[0], atol=1e-9)
        np.testing.assert_allclose(res[f"{b}.body.r[2]"], res["heave.s"] + r[1], atol=1e-9)


@pytest.mark.parametrize("concept", ["Concept1", "Concept2"])
@pytest.mark.parametrize("key", ["velocity_m_s", "draft_m", "motor_speed_rpm"])
def test_table2_targets_within_15_percent(concept, key):
    _, res = run(concept)
    assert at(res, key) == pytest.approx(PAPER[concept][key], rel=0.15)


@pytest.mark.parametrize("concept", [
    pytest.param("Concept1", marks=pytest.mark.xfail(strict=True, reason=(
        "thrust cannot match the paper and conserve energy: 111 N at 3.56 m/s is 395 W of "
        "thrust power; six 12.5 % panels of 0.333 m2 give at most 152 W at 610 W/m2"))),
    pytest.param("Concept2", marks=pytest.mark.xfail(strict=True, reason=(
        "thrust cannot match the paper and conserve energy: 118 N at 3.53 m/s is 417 W of "
        "thrust power; six 21.5 % panels of 0.297 m2 give at most 234 W at 610 W/m2"))),
])
def test_table2_thrust(concept):
    _, res = run(concept)
    assert at(res, "thrust_N") == pytest.approx(PAPER[concept]["thrust_N"], rel=0.15)


def test_table2_panel_rows_and_concept2_floats_deeper():
    _, r1 = run("Concept1")
    _, r2 = run("Concept2")
    for res, eta, area, total, mass in ((r1, 0.125, 0.333, 1.99, 3.24), (r2, 0.215, 0.297, 1.78, 5.40)):
        assert at(res, "panel_efficiency") == eta
        assert at(res, "panel_area_m2") == area
        assert at(res, "panels_area_m2") == pytest.approx(total, abs=0.01)
        assert at(res, "panels_mass_kg") == pytest.approx(mass)
    assert at(r2, "draft_m") > at(r1, "draft_m")


@pytest.mark.parametrize("name", ["SolarBoat", "Concept2", "Concept1MPPT", "Concept2MPPT",
                                  "JetBoat", "CatamaranBoat", "WindBoat"])
def test_energy_chain_holds_at_every_instant(name):
    _, res = run(name)
    sl = res.time > 0.05
    tol = 1e-6
    assert np.all(res["P_thrust_W"][sl] <= res["P_shaft_W"][sl] + tol)
    assert np.all(res["P_shaft_W"][sl] <= res["P_electric_W"][sl] + tol)
    assert np.all(res["P_electric_W"][sl] <= res["P_solar_W"][sl] + tol)
    assert at(res, "velocity_m_s", 30) > 1.0
    e = [float(res[k][-1]) for k in ("E_solar_J", "E_electric_J", "E_shaft_J", "E_thrust_J")]
    assert e[0] > e[1] > e[2] > e[3] > 0


AUDIT = """
model AuditBoat "Concept 1 with the integrals of every loss"
  extends NavalArchitecture.Simulations.Concept1;
  Real E_joule(start = 0, fixed = true);
  Real E_friction(start = 0, fixed = true);
  Real E_gear(start = 0, fixed = true);
  Real E_drag(start = 0, fixed = true);
  Real E_heave(start = 0, fixed = true);
equation
  der(E_joule) = boat.propulsion.motor.resistor.LossPower;
  der(E_friction) = boat.propulsion.motor.friction.lossPower;
  der(E_gear) = boat.propulsion.gearbox.P_loss;
  der(E_drag) = boat.buoyancy.hull.P_drag;
  der(E_heave) = -boat.buoyancy.hull.F_damping*boat.buoyancy.hull.V_heave;
end AuditBoat;
"""


def test_energy_audit_integrated_over_the_run():
    _, res = run("AuditBoat", AUDIT)
    L, J = 1e-4, 2e-5   # Speed700 motor
    i = res["boat.propulsion.motor.i"]
    w = res["boat.propulsion.motor.w"]
    stored = 0.5 * L * i**2 + 0.5 * J * w**2
    # electrical energy in = losses + magnetic and rotor energy + energy on the propeller shaft
    lhs = res["E_electric_J"]
    rhs = res["E_joule"] + res["E_friction"] + res["E_gear"] + stored + res["E_shaft_J"]
    np.testing.assert_allclose(lhs, rhs, rtol=1e-4, atol=1e-3 * lhs[-1] * 1e-2)
    # the boat's surge: thrust work = drag work + kinetic energy of all the bodies together
    masses = [float(res[n][-1]) for n in res.names if n.endswith(".body.m")]
    M = sum(masses)
    assert M == pytest.approx(22 + 12.3 + 3.24 + 0.6 + 0.25 + 0.1)
    v = res["velocity_m_s"]
    np.testing.assert_allclose(res["E_thrust_J"], res["E_drag"] + 0.5 * M * v**2,
                               rtol=1e-4, atol=1e-2)
    # the propeller loses energy, the shaft never gains from the water
    assert res["E_shaft_J"][-1] > res["E_thrust_J"][-1]
    assert res["E_heave"][-1] > 0


K_B, Q_E = 1.380649e-23, 1.602176634e-19


def array_mpp(Isc, Voc, Ns, n, Rs, Rsh, G=610.0, panels=6):
    """The array's maximum power, from the single-diode law solved here."""
    a = Ns * n * K_B * 298.15 / Q_E
    I0 = (Isc * (1 + Rs / Rsh) - Voc / Rsh) / (math.exp(Voc / a) - math.exp(Isc * Rs / a))
    Iph = (I0 * (math.exp(Voc / a) - 1) + Voc / Rsh) * G / 1000

    def current(V):
        return brentq(lambda I: Iph - I0 * (math.exp((V + I * Rs) / a) - 1) - (V + I * Rs) / Rsh - I,
                      -1, 10)
    best = minimize_scalar(lambda V: -V * current(V), bounds=(0.5 * Voc, Voc), method="bounded",
                           options={"xatol": 1e-8})
    return -best.fun * panels


PANELS = {"1": (2.58, 21.6, 36, 1.3, 0.40369932686, 1064.41520524),
          "2": (3.62, 21.8, 32, 1.1, 0.12795563156, 920.64807203)}


@pytest.mark.parametrize("c", ["1", "2"])
def test_mppt_converter_holds_the_array_at_its_maximum_power_point(c):
    _, res = run(f"Concept{c}MPPT")
    mpp = array_mpp(*PANELS[c])
    assert at(res, "boat.energy.converter.P_in") == pytest.approx(mpp, rel=1e-3)
    assert at(res, "P_electric_W") == pytest.approx(0.95 * mpp, rel=1e-3)


def test_direct_wiring_wastes_the_better_panels_and_mppt_pays_off():
    """The paper's conclusion, tested: wired straight to the motor the operating point sits on
    the voltage side of the PV curve, where the motor's back-EMF, not the panels' power, sets the
    speed; Concept 2 then uses a smaller share of its panels' power and gains little speed. With
    MPPT the 21.5 % panels pay off."""
    v = {n: at(run(n)[1], "velocity_m_s") for n in ("Concept1", "Concept2", "Concept1MPPT", "Concept2MPPT")}
    use1 = at(run("Concept1")[1], "P_electric_W") / array_mpp(*PANELS["1"])
    use2 = at(run("Concept2")[1], "P_electric_W") / array_mpp(*PANELS["2"])
    assert use2 < use1 < 0.9
    gain_direct = v["Concept2"] / v["Concept1"] - 1
    gain_mppt = v["Concept2MPPT"] / v["Concept1MPPT"] - 1
    assert 0 < gain_direct < 0.10
    assert gain_mppt > 0.10 and gain_mppt > 2 * gain_direct
    assert v["Concept1MPPT"] > v["Concept1"] and v["Concept2MPPT"] > v["Concept2"]


def test_library_check_passes():
    report = pml.check("NavalArchitecture")
    for cls in ("NavalArchitecture.Simulations.SolarBoat", "NavalArchitecture.Simulations.Concept2",
                "NavalArchitecture.SystemsOfInterest.JetConcept",
                "NavalArchitecture.Components.Propellers.B3_50_PD080_D65Propeller"):
        assert cls in report.models
    # the simulations are complete: no outer without its inner at Level 1
    assert not any(w.code == "I314" and "Simulations." in w.message for w in report.warnings)


WRONG_KIND = """
model WrongKind
  extends NavalArchitecture.Simulations.SolarBoat(redeclare NavalArchitecture.SystemsOfInterest.Concept1 boat(
    redeclare NavalArchitecture.Subsystems.SingleHull propulsion));
end WrongKind;
"""
NO_ENVIRONMENT = """
model NoEnvironment
  inner PlanarMechanics.PlanarWorld planarWorld;
  NavalArchitecture.SystemsOfInterest.Concept1 boat;
  PlanarMechanics.Parts.Fixed world;
equation
  connect(world.frame, boat.frame_a);
end NoEnvironment;
"""
NO_VALUE = """
package MyBoats
  record MyPanelData "a datasheet without Isc"
    extends NavalArchitecture.Components.SolarPanels.Records.PanelData(m = 0.5, length = 0.6,
      width = 0.5, height = 0.02, cost = 50, A = 0.3, eta_ref = 0.15, Voc = 21, Vmp = 17,
      Imp = 2.6, Ns = 36, nIdeal = 1.2, Rs = 0.3, Rsh = 500, source = "mine");
  end MyPanelData;
  model MyPanel
    extends NavalArchitecture.Components.SolarPanels.PartialPanel(redeclare MyPanelData data);
  end MyPanel;
  model MyBoat
    extends NavalArchitecture.Simulations.SolarBoat(redeclare NavalArchitecture.SystemsOfInterest.Concept1 boat(
      redeclare NavalArchitecture.Subsystems.SolarToElectricalConcept1 energy(redeclare MyPanel panel)));
  end MyBoat;
end MyBoats;
"""


@pytest.mark.parametrize("name,source,code,words", [
    ("WrongKind", WRONG_KIND, "I311", ["not plug-compatible", "'p'", "is missing"]),
    ("NoEnvironment", NO_ENVIRONMENT, "I314", ["environment", "no matching inner"]),
    ("MyBoats.MyBoat", NO_VALUE, "R701", ["data.Isc", "has no value"]),
])
def test_user_errors_are_clear(name, source, code, words):
    with pytest.raises(pml.PmlError) as err:
        pml.compile(name, source=source).simulate()
    d = err.value.diagnostics[0]
    assert d.code == code
    text = err.value.render()
    for w in words:
        assert w in text, text
    assert "Traceback" not in text


def test_pml_simulate_solar_boat_from_the_command_line(tmp_path):
    out = tmp_path / "boat.csv"
    p = subprocess.run([sys.executable, "-m", "pymodelica_lite.cli", "simulate", "SolarBoat",
                        "-o", str(out), "-q"], capture_output=True, text=True, timeout=300,
                       check=False)
    assert p.returncode == 0, p.stderr
    header = out.read_text().splitlines()[0]
    for k in ("velocity_m_s", "draft_m", "motor_speed_rpm", "thrust_N", "P_electric_W"):
        assert k in header


def test_the_readme_examples_add_a_component_at_every_level():
    import re
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "library" / "NavalArchitecture" / "README.md")
    blocks = re.findall(r"```modelica\n(.*?)```", readme.read_text(), flags=re.DOTALL)
    assert len(blocks) == 4
    source = "package ReadmeBoats\n" + "".join(blocks) + "end ReadmeBoats;\n"
    _, res = run("ReadmeBoats.Concept3Trial", source)
    # the 800-size power train reaches the boat and moves it; the energy chain holds
    assert float(res["boat.propulsion.motor.data.k"][-1]) == 0.016
    assert at(res, "velocity_m_s") > 2
    assert at(res, "P_thrust_W") < at(res, "P_shaft_W") < at(res, "P_electric_W") < at(res, "P_solar_W")


FORWARD = """
model ForwardPanels "Concept 1 with its panels on the forward half of the deck"
  extends NavalArchitecture.Simulations.SolarBoat(redeclare NavalArchitecture.SystemsOfInterest.Concept1 boat(
    redeclare NavalArchitecture.Subsystems.SolarToElectricalConcept1Forward energy));
end ForwardPanels;
"""


@pytest.mark.parametrize("name,source", [("SolarBoat", None), ("ForwardPanels", FORWARD)])
def test_pitch_is_constrained_and_the_joints_carry_the_weights_moment(name, source):
    """Pitch is held by the joints: in steady state the moment they carry is the weights'
    moment about the keel origin, g sum(m_i x_i) (the water forces act at the origin); where
    the panels sit changes that moment, not the speed or the draft."""
    _, res = run(name, source) if source else run(name)
    bodies = sorted({n[:-len(".body.m")] for n in res.names if n.endswith(".body.m")})
    moment = 9.81 * sum(float(res[f"{b}.body.m"][-1]) * float(res[f"{b}.mount.r[1]"][-1])
                        for b in bodies)
    assert float(res["surge.frame_a.t"][-1]) == pytest.approx(moment, rel=1e-3)
    assert np.max(np.abs(res["boat.buoyancy.hull.body.phi"])) < 1e-15
    _, even = run("SolarBoat")
    assert at(res, "velocity_m_s") == pytest.approx(at(even, "velocity_m_s"), rel=1e-5)
    assert at(res, "draft_m") == pytest.approx(at(even, "draft_m"), rel=1e-5)


MSL = Path(os.environ.get("PML_MSL", Path(__file__).resolve().parents[3] / "shared" / "msl-4.1.0"))


@pytest.mark.skipif(not (MSL / "Modelica" / "package.mo").is_file(),
                    reason=f"the real MSL 4.1.0 is not at {MSL} (set PML_MSL)")
@pytest.mark.parametrize("concept", ["Concept1", "Concept2"])
def test_the_boat_on_the_real_msl_gives_the_same_results(concept):
    """With the real MSL 4.1.0 first on the path (issue 12), the boat's Modelica parts (pins,
    resistors, inductors, EMF, inertias, dampers, sources) are the real library's, and the
    results are the bundled library's: both were written from the same physics. (Their
    equations differ in form: the real resistor has a heat port and R_actual; the two runs
    differ by a few 1e-6 relative, the integration error at the experiment's tolerance 1e-6.)"""
    m = pml.compile(SIM + concept, path=[MSL])
    files = {Path(eq.span.file).resolve() for eq in m.flat.equations if eq.span is not None}
    assert any(f.is_relative_to(MSL.resolve()) for f in files)  # equations from the real MSL
    res = m.simulate()
    _, ours = run(concept)
    for k in ("velocity_m_s", "draft_m", "motor_speed_rpm", "thrust_N", "P_electric_W"):
        assert at(res, k) == pytest.approx(at(ours, k), rel=3e-5), k
