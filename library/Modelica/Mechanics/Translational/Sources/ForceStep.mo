within Modelica.Mechanics.Translational.Sources;
model ForceStep "Force that steps from offsetForce to offsetForce + stepForce at startTime"
  extends Modelica.Mechanics.Translational.Interfaces.PartialForce;
  parameter SI.Force stepForce(start=1) "Height of the step (negative: a load)";
  parameter SI.Force offsetForce(start=0) "Force before the step";
  parameter SI.Time startTime = 0 "Time of the step";
equation
  // the force pushing the flange in axis direction is offset + step; f is its reaction
  f = -offsetForce - (if time < startTime then 0 else stepForce);
end ForceStep;
