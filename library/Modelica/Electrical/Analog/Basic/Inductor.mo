within Modelica.Electrical.Analog.Basic;
model Inductor "Linear inductor"
  extends Interfaces.OnePort(i(start=0));
  parameter SI.Inductance L(start=1) "Inductance";
equation
  // Faraday's law: the voltage changes the flux L*i
  L*der(i) = v;
end Inductor;
