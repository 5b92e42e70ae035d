within Modelica.Mechanics.Translational.Interfaces;
partial model PartialForce "Force acting between the flange and the (optional) support"
  extends PartialElementaryOneFlangeAndSupport2;
  SI.Force f "Force on the flange, positive in axis direction (= -flange.f)";
equation
  f = -flange.f;
end PartialForce;
