within Modelica.Mechanics.Translational.Sources;
model QuadraticSpeedDependentForce "Force growing with the square of the flange's speed"
  extends Modelica.Mechanics.Translational.Interfaces.PartialForce;
  parameter SI.Force f_nominal "Force pushing the flange at v_nominal (negative: a load, e.g. air drag)";
  parameter Boolean ForceDirection = true "If true, the force has the same direction for both directions of motion";
  parameter SI.Velocity v_nominal(min=Modelica.Constants.eps) "Speed at which the force is f_nominal";
  SI.Velocity v "Velocity of the flange relative to the support (= der(s))";
equation
  v = der(s);
  // pushing force f_nominal*(v/v_nominal)^2; with ForceDirection = false it changes sign with
  // the motion (a drag that always opposes the motion when f_nominal < 0)
  if ForceDirection then
    f = -f_nominal*(v/v_nominal)^2;
  else
    f = -f_nominal*smooth(1, if v >= 0 then (v/v_nominal)^2 else -(v/v_nominal)^2);
  end if;
end QuadraticSpeedDependentForce;
