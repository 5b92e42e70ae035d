within Modelica.Mechanics.Rotational.Sources;
model TorqueStep "Torque that steps from offsetTorque to offsetTorque + stepTorque at startTime"
  extends Modelica.Mechanics.Rotational.Interfaces.PartialTorque;
  parameter SI.Torque stepTorque(start=1) "Height of the step";
  parameter SI.Torque offsetTorque(start=0) "Torque before the step";
  parameter SI.Time startTime = 0 "Time of the step";
equation
  flange.tau = -offsetTorque - (if time < startTime then 0 else stepTorque);
end TorqueStep;
