within Modelica.Mechanics.Translational.Sources;
model ForceStep "Force that steps from offsetForce to offsetForce + stepForce at startTime"
  extends Modelica.Mechanics.Translational.Interfaces.PartialForce;
  parameter SI.Force stepForce(start=1) "Height of the step";
  parameter SI.Force offsetForce(start=0) "Force before the step";
  parameter SI.Time startTime = 0 "Time of the step";
equation
  f = offsetForce + (if time < startTime then 0 else stepForce);
end ForceStep;
