within Modelica.Mechanics.Translational.Examples;
model SignConvention "A positive force accelerates in axis direction, whichever flange it acts on"
  extends Modelica.Icons.Example;
  // Reference result: all three masses follow v = t, s = t^2/2, i.e. a = 1 m/s2 from rest at 0,
  // hence a force of 1 N on a mass of 1 kg in each of the three systems.
  // One signal source drives all three force elements; with a fixed point for the support of
  // force3 this gives 41 scalar unknowns, the number reported for the reference translation.

  Modelica.Blocks.Sources.Constant constant1(k=1) "Force of all three systems, N";

  // System 1: the force pushes at flange_a of the mass.
  Modelica.Mechanics.Translational.Sources.Force force1 "Acts on mass1.flange_a";
  Modelica.Mechanics.Translational.Components.Mass mass1(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 1";

  // System 2: the force pulls at flange_b of the mass; same motion as system 1.
  Modelica.Mechanics.Translational.Sources.Force force2 "Acts on mass2.flange_b";
  Modelica.Mechanics.Translational.Components.Mass mass2(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 2";

  // System 3: the force element has a support, held by a fixed point; the force acts between
  // support and flange. Drawn mirrored, its arrow points against the mass's arrow, but the
  // equations are the same: +f on the flange (thus on mass3), -f on the fixed support.
  Modelica.Mechanics.Translational.Sources.Force force3(useSupport=true) "Acts on mass3, reaction on fixed";
  Modelica.Mechanics.Translational.Components.Fixed fixed "Support of force3";
  Modelica.Mechanics.Translational.Components.Mass mass3(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 3";
equation
  connect(constant1.y, force1.f);
  connect(force1.flange, mass1.flange_a);
  connect(constant1.y, force2.f);
  connect(force2.flange, mass2.flange_b);
  connect(constant1.y, force3.f);
  connect(force3.support, fixed.flange);
  connect(force3.flange, mass3.flange_b);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>A force source acts with +f on its flange and with -f on its
support. It does not matter to which flange of a mass the force is connected: a positive force
moves the mass in axis direction.</p></html>"));
end SignConvention;
