within Modelica.Mechanics.Translational.Examples;
model SignConvention "A positive force accelerates in axis direction, whichever flange it acts on"
  extends Modelica.Icons.Example;
  // Reference result: all three masses follow v = t, s = t^2/2, i.e. a = 1 m/s2, from rest at 0;
  // hence force 1 N on mass 1 kg in each of the three systems.

  // System 1: the force pushes at flange_a of the mass.
  Modelica.Blocks.Sources.Constant constant1(k=1) "Force of system 1, N";
  Modelica.Mechanics.Translational.Sources.Force force1 "Acts on mass1.flange_a";
  Modelica.Mechanics.Translational.Components.Mass mass1(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 1";

  // System 2: the force pulls at flange_b of the mass; same motion as system 1.
  Modelica.Blocks.Sources.Constant constant2(k=1) "Force of system 2, N";
  Modelica.Mechanics.Translational.Sources.Force force2 "Acts on mass2.flange_b";
  Modelica.Mechanics.Translational.Components.Mass mass2(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 2";

  // System 3: the force element is turned round: its flange is held by a fixed point and its
  // support drives the mass. The reaction on the support is opposite to the force, so the
  // signal is -1 N to get the same motion as in systems 1 and 2.
  Modelica.Blocks.Sources.Constant constant3(k=-1) "Force of system 3, N";
  Modelica.Mechanics.Translational.Sources.Force force3(useSupport=true) "Force element with support";
  Modelica.Mechanics.Translational.Components.Fixed fixed "Holds the flange of force3";
  Modelica.Mechanics.Translational.Components.Mass mass3(
    m=1,
    L=1,
    s(fixed=true, start=0),
    v(fixed=true, start=0)) "Mass of system 3";
equation
  connect(constant1.y, force1.f);
  connect(force1.flange, mass1.flange_a);
  connect(constant2.y, force2.f);
  connect(force2.flange, mass2.flange_b);
  connect(constant3.y, force3.f);
  connect(force3.flange, fixed.flange);
  connect(force3.support, mass3.flange_b);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>A force source acts with +f on its flange and with -f on its
support. It does not matter to which flange of a mass the force is connected: a positive force
moves the mass in axis direction.</p></html>"));
end SignConvention;
