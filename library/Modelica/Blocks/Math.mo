within Modelica.Blocks;
package Math "Mathematical functions of signals, as blocks"
  extends Modelica.Icons.Package;

  block Gain "Output the input times a gain: y = k*u"
    parameter Real k(start=1) "Gain";
    Interfaces.RealInput u "Input signal";
    Interfaces.RealOutput y "Output signal (k*u)";
    extends Modelica.Blocks.Icons.Block;
  equation
    y = k*u;
  end Gain;

  block Add "Weighted sum of two inputs: y = k1*u1 + k2*u2"
    extends Interfaces.SI2SO;
    parameter Real k1 = +1 "Weight of u1";
    parameter Real k2 = +1 "Weight of u2";
  equation
    y = k1*u1 + k2*u2;
  end Add;

  block Add3 "Weighted sum of three inputs: y = k1*u1 + k2*u2 + k3*u3"
    extends Modelica.Blocks.Icons.Block;
    parameter Real k1 = +1 "Weight of u1";
    parameter Real k2 = +1 "Weight of u2";
    parameter Real k3 = +1 "Weight of u3";
    Interfaces.RealInput u1 "First input signal";
    Interfaces.RealInput u2 "Second input signal";
    Interfaces.RealInput u3 "Third input signal";
    Interfaces.RealOutput y "Weighted sum";
  equation
    y = k1*u1 + k2*u2 + k3*u3;
  end Add3;

  block Feedback "Difference of a command and a feedback: y = u1 - u2"
    Interfaces.RealInput u1 "Command";
    Interfaces.RealInput u2 "Feedback, subtracted";
    Interfaces.RealOutput y "Error u1 - u2";
    extends Modelica.Blocks.Icons.Block;
  equation
    y = u1 - u2;
  end Feedback;

  block Product "Product of two inputs: y = u1*u2"
    extends Interfaces.SI2SO;
  equation
    y = u1*u2;
  end Product;

  block Division "Quotient of two inputs: y = u1/u2"
    extends Interfaces.SI2SO;
  equation
    y = u1/u2;
  end Division;

  block Abs "Absolute value of the input: y = |u|"
    extends Interfaces.SISO;
    parameter Boolean generateEvent = false "If true, the sign change of u is an event"
      annotation(Evaluate=true);
  equation
    // without events the kink at u = 0 is passed by the integrator's error control
    y = if generateEvent then (if u >= 0 then u else -u) else (if noEvent(u >= 0) then u else -u);
  end Abs;

  block Sign "Sign of the input: y = 1, 0 or -1"
    extends Interfaces.SISO;
    parameter Boolean generateEvent = false "If true, the sign change of u is an event"
      annotation(Evaluate=true);
  equation
    y = if generateEvent then (if u > 0 then 1 elseif u < 0 then -1 else 0)
      else (if noEvent(u > 0) then 1 elseif noEvent(u < 0) then -1 else 0);
  end Sign;

  block Sqrt "Square root of the input (u >= 0)"
    extends Interfaces.SISO;
  equation
    y = sqrt(u);
  end Sqrt;

  block Sin "Sine of the input angle"
    extends Interfaces.SISO(u(unit="rad"));
  equation
    y = Modelica.Math.sin(u);
  end Sin;

  block Cos "Cosine of the input angle"
    extends Interfaces.SISO(u(unit="rad"));
  equation
    y = Modelica.Math.cos(u);
  end Cos;

  block Max "Larger of two inputs"
    extends Interfaces.SI2SO;
  equation
    y = max(u1, u2);
  end Max;

  block Min "Smaller of two inputs"
    extends Interfaces.SI2SO;
  equation
    y = min(u1, u2);
  end Min;

  block InverseBlockConstraints "Pairs two inputs and two outputs by u1 = u2 and y1 = y2, for inverse models"
    Interfaces.RealInput u1 "Input 1, constrained to equal u2";
    Interfaces.RealInput u2 "Input 2, constrained to equal u1";
    Interfaces.RealOutput y1 "Output 1, equal to y2";
    Interfaces.RealOutput y2 "Output 2, equal to y1";
  equation
    // no causal relation: the block only states two constraints, so that the block diagram
    // connected to it is solved backwards (the output of a model is given, its input found)
    u1 = u2;
    y1 = y2;
  end InverseBlockConstraints;

  annotation(Documentation(info="<html><p>Blocks computing an output from their inputs with no
memory.</p></html>"));
end Math;
