within Modelica.Mechanics.Translational.Sources;
model Force "Force given by an input signal, acting on the flange (reaction on the support)"
  extends Modelica.Mechanics.Translational.Interfaces.PartialElementaryOneFlangeAndSupport2;
  Modelica.Blocks.Interfaces.RealInput f(unit="N") "Force on the flange, positive in axis direction";
equation
  flange.f = -f;
end Force;
