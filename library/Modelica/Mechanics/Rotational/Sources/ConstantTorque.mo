within Modelica.Mechanics.Rotational.Sources;
model ConstantTorque "Constant torque on the flange"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialTorque;
  parameter SI.Torque tau_constant "Value of the torque (positive about the axis)";
  SI.AngularVelocity w "Angular velocity of the flange relative to the support (= der(phi))";
  SI.Torque tau "Torque on the flange (= -flange.tau)";
equation
  w = der(phi);
  tau = -flange.tau;
  tau = tau_constant;
end ConstantTorque;
