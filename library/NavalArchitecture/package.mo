package NavalArchitecture "Naval architecture library for the early-stage design of small autonomous boats (partial-complete method, four system levels)"
  import SI = Modelica.Units.SI;

  annotation(version="0.1.0",
    Documentation(info="<html><p>A boat is assembled in four system levels, each a package:
<code>Components</code> (Level 4: solar panels, motors, gearboxes, propellers, jets, hulls,
windmills, overhead, converters), <code>Subsystems</code> (Level 3: solar to electrical,
electrical to thrust, buoyancy generation, overhead structures, wind to electrical),
<code>SystemsOfInterest</code> (Level 2: the boat concepts) and <code>Simulations</code>
(Level 1: a concept in an environment, ready to simulate).</p>
<p>Every level follows the partial-complete method: a partial record declares the parameters of a
component type and complete records give them values (with their sources); a partial component
declares its record <code>replaceable</code>, its connectors and its equations, and complete
components <code>redeclare</code> the record. Subsystems declare <code>replaceable</code>
components <code>constrainedby</code> their partial type, systems of interest do the same with
subsystems, and a simulation with the concept: swapping a component, a subsystem or a whole
concept is one redeclaration.</p>
<p>Mechanics: every component with mass carries its own body (PlanarMechanics) rigidly attached
to the boat's shared planar frame (x = surge, forward; y = heave, up; the paper's z); the
compiler's index reduction turns the rigid attachments into one set of states. Pitch is
constrained: the boat is held by two prismatic joints (surge, heave) to the world, as the paper's
two degrees of freedom. Electrical parts come from Modelica.Electrical.Analog, shafts from
Modelica.Mechanics.Rotational. See README.md beside this file for how to add a component at each
level.</p></html>"));
end NavalArchitecture;
