within Modelica.Blocks;
package Types "Enumerations used as parameter types by the blocks"
  extends Modelica.Icons.TypesPackage;

  type Init = enumeration(
      NoInit "No initial equations: start values are guesses",
      SteadyState "The state derivatives are zero at the start",
      InitialState "The states start at their start parameters",
      InitialOutput "The output starts at y_start (the other states in steady state where possible)")
    "How a block with states is initialized" annotation(Evaluate=true);

  type SimpleController = enumeration(
      P "Proportional only",
      PI "Proportional and integral",
      PD "Proportional and derivative",
      PID "Proportional, integral and derivative")
    "Which parts a simple controller has" annotation(Evaluate=true);

  type LimiterHomotopy = enumeration(
      NoHomotopy "The limited expression is used during initialization too",
      Linear "During homotopy initialization, the output equals the input",
      UpperLimit "During homotopy initialization, the output is held at the upper limit",
      LowerLimit "During homotopy initialization, the output is held at the lower limit")
    "Which simplified model a limiter offers to homotopy-based initialization" annotation(Evaluate=true);

  type Smoothness = enumeration(
      LinearSegments "Linear interpolation between the table points",
      ContinuousDerivative "Akima spline through the table points (not offered by this library)",
      ConstantSegments "Value of the table point at the left end of the segment",
      MonotoneContinuousDerivative1 "Fritsch-Butland spline (not offered by this library)",
      MonotoneContinuousDerivative2 "Steffen spline (not offered by this library)",
      ModifiedContinuousDerivative "Modified Akima spline (not offered by this library)")
    "How a table is interpolated between its points" annotation(Evaluate=true);

  annotation(Documentation(info="<html><p>The enumerations are evaluated at translation time
(<code>Evaluate=true</code>): they select equations, not values.</p></html>"));
end Types;
