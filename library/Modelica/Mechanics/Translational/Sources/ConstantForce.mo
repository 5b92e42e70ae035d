within Modelica.Mechanics.Translational.Sources;
model ConstantForce "Constant force on the flange"
  extends Modelica.Mechanics.Translational.Interfaces.PartialForce;
  parameter SI.Force f_constant "Force pushing the flange in axis direction (negative: a load)";
equation
  // the flange is pushed with f_constant, so its flow variable is the opposite
  f = -f_constant;
end ConstantForce;
