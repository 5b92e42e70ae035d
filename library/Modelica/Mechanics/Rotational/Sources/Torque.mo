within Modelica.Mechanics.Rotational.Sources;
model Torque "Torque given by an input signal, acting on the flange (reaction on the support)"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialElementaryOneFlangeAndSupport2;
  Modelica.Blocks.Interfaces.RealInput tau(unit="N.m")
    "Torque on the flange, positive about the axis direction";
equation
  flange.tau = -tau;
end Torque;
