within Modelica.Blocks;
package Nonlinear "Blocks with a nonlinear, static or rate-limited, input/output relation"
  extends Modelica.Icons.Package;

  block Limiter "Output the input clipped to [uMin, uMax]"
    parameter Real uMax(start=1) "Upper limit";
    parameter Real uMin = -uMax "Lower limit";
    parameter Boolean strict = false "If true, the limits are applied without events (noEvent)"
      annotation(Evaluate=true);
    parameter Types.LimiterHomotopy homotopyType = Modelica.Blocks.Types.LimiterHomotopy.Linear
      "Simplified model used by homotopy-based initialization" annotation(Evaluate=true);
    extends Interfaces.SISO;
  protected
    Real simplifiedExpr "What the output is in the simplified model of homotopy";
  equation
    assert(uMax >= uMin, "Limiter: uMax must not be less than uMin");
    simplifiedExpr = if homotopyType == Types.LimiterHomotopy.Linear then u
      elseif homotopyType == Types.LimiterHomotopy.UpperLimit then uMax
      elseif homotopyType == Types.LimiterHomotopy.LowerLimit then uMin
      else 0;
    // the clipped input; continuous in u, with a kink at each limit (homotopy's arguments are
    // positional: actual, simplified)
    if strict then
      if homotopyType == Types.LimiterHomotopy.NoHomotopy then
        y = smooth(0, noEvent(if u > uMax then uMax elseif u < uMin then uMin else u));
      else
        y = homotopy(smooth(0, noEvent(if u > uMax then uMax elseif u < uMin then uMin else u)),
          simplifiedExpr);
      end if;
    else
      if homotopyType == Types.LimiterHomotopy.NoHomotopy then
        y = smooth(0, if u > uMax then uMax elseif u < uMin then uMin else u);
      else
        y = homotopy(smooth(0, if u > uMax then uMax elseif u < uMin then uMin else u),
          simplifiedExpr);
      end if;
    end if;
  end Limiter;

  block DeadZone "Output zero inside [uMin, uMax], the distance to the nearer limit outside"
    parameter Real uMax(start=1) "Upper end of the dead zone";
    parameter Real uMin = -uMax "Lower end of the dead zone";
    extends Interfaces.SISO;
  equation
    assert(uMax >= uMin, "DeadZone: uMax must not be less than uMin");
    y = smooth(0, if u > uMax then u - uMax elseif u < uMin then u - uMin else 0);
  end DeadZone;

  block SlewRateLimiter "Output that follows the input with a rate of change limited to [Falling, Rising]"
    import Modelica.Constants.small;
    parameter Real Rising(min=small) = 1 "Largest rate of increase of y, per second";
    parameter Real Falling(max=-small) = -Rising "Largest rate of decrease of y (negative), per second";
    parameter SI.Time Td(min=small) = 0.001
      "Time constant with which y follows u while the rate is within its limits";
    parameter Modelica.Blocks.Types.Init initType = Modelica.Blocks.Types.Init.SteadyState
      "How the block is initialized" annotation(Evaluate=true);
    parameter Real y_start = 0 "Initial or guess value of the output (the state)";
    parameter Boolean strict = false "If true, the limits are applied without events (noEvent)"
      annotation(Evaluate=true);
    extends Interfaces.SISO;
  protected
    Real val = (u - y)/Td "Rate at which a first-order lag of time constant Td would move y";
  initial equation
    if initType == Modelica.Blocks.Types.Init.SteadyState then
      der(y) = 0;
    elseif initType == Modelica.Blocks.Types.Init.InitialState
        or initType == Modelica.Blocks.Types.Init.InitialOutput then
      y = y_start;
    end if;
  equation
    // y is a first-order lag of u whose rate is clipped to [Falling, Rising]
    if strict then
      der(y) = smooth(0, noEvent(if val < Falling then Falling elseif val > Rising then Rising else val));
    else
      der(y) = if val < Falling then Falling elseif val > Rising then Rising else val;
    end if;
  end SlewRateLimiter;

  annotation(Documentation(info="<html><p>Limiters and dead zones.</p></html>"));
end Nonlinear;
