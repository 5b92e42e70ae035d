within Modelica.Mechanics.Rotational.Sources;
model QuadraticSpeedDependentTorque "Torque growing with the square of the flange's speed"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialTorque;
  parameter SI.Torque tau_nominal "Torque driving the flange at w_nominal (negative: a load, e.g. a fan)";
  parameter Boolean TorqueDirection = true "If true, the torque has the same direction for both directions of rotation";
  parameter SI.AngularVelocity w_nominal(min=Modelica.Constants.eps) "Speed at which the torque is tau_nominal";
  SI.AngularVelocity w "Angular velocity of the flange relative to the support (= der(phi))";
  SI.Torque tau "Torque driving the flange (= -flange.tau)";
equation
  w = der(phi);
  tau = -flange.tau;
  // tau_nominal*(w/w_nominal)^2; with TorqueDirection = false it changes sign with the
  // rotation (a load that always opposes the motion when tau_nominal < 0)
  if TorqueDirection then
    tau = tau_nominal*(w/w_nominal)^2;
  else
    tau = tau_nominal*smooth(1, if w >= 0 then (w/w_nominal)^2 else -(w/w_nominal)^2);
  end if;
end QuadraticSpeedDependentTorque;
