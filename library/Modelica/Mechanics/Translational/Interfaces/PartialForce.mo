within Modelica.Mechanics.Translational.Interfaces;
partial model PartialForce "Force acting between the flange and the (optional) support"
  extends PartialElementaryOneFlangeAndSupport2;
  SI.Force f "Force at the flange (= flange.f; a negative f accelerates the flange in axis direction)";
equation
  // MSL's sign convention: f is the flow variable of the flange, the force the flange exerts on
  // the source; the force the source exerts on what is connected is -f.
  f = flange.f;
end PartialForce;
