within Modelica.Mechanics.Translational.Sources;
model ConstantForce "Constant force on the flange"
  extends Modelica.Mechanics.Translational.Interfaces.PartialForce;
  parameter SI.Force f_constant "Value of the force (positive in axis direction)";
equation
  f = f_constant;
end ConstantForce;
