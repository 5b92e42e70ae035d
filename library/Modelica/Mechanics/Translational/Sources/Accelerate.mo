within Modelica.Mechanics.Translational.Sources;
model Accelerate "Flange moved with the acceleration given by an input signal"
  extends Modelica.Mechanics.Translational.Interfaces.PartialElementaryOneFlangeAndSupport2(
    s(start=0, fixed=true, stateSelect=StateSelect.prefer));
  SI.Velocity v(start=0, fixed=true, stateSelect=StateSelect.prefer) "Velocity of the flange relative to the support";
  SI.Acceleration a "Acceleration of the flange relative to the support";
  Modelica.Blocks.Interfaces.RealInput a_ref(unit="m/s2") "Demanded acceleration";
equation
  v = der(s);
  a = der(v);
  a = a_ref;
end Accelerate;
