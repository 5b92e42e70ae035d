within Modelica.Blocks;
package Continuous "Linear continuous-time blocks: integrators, lags, filters and controllers"
  extends Modelica.Icons.Package;
  import Modelica.Blocks.Types.Init;

  block Integrator "Output the integral of the gain times the input: der(y) = k*u"
    parameter Real k = 1 "Gain (unit: that of y over that of u, per second)";
    parameter Boolean use_reset = false "If true, the reset port exists"
      annotation(Evaluate=true, HideResult=true);
    parameter Boolean use_set = false
      "If true (and use_reset), the set port exists and gives the value y takes at a reset"
      annotation(Evaluate=true, HideResult=true);
    parameter Init initType = Init.InitialState "How the block is initialized"
      annotation(Evaluate=true);
    parameter Real y_start = 0 "Initial or guess value of the output (the state)";
    extends Interfaces.SISO(y(start=y_start));
    Modelica.Blocks.Interfaces.BooleanInput reset if use_reset
      "When it becomes true, y is set to set (or to y_start)";
    Modelica.Blocks.Interfaces.RealInput set if use_reset and use_set "Value of y after a reset";
  protected
    Modelica.Blocks.Interfaces.BooleanOutput local_reset "The reset signal, false without the port";
    Modelica.Blocks.Interfaces.RealOutput local_set "The value after a reset (y_start without the port)";
  initial equation
    if initType == Init.SteadyState then
      der(y) = 0;
    elseif initType == Init.InitialState or initType == Init.InitialOutput then
      y = y_start;
    end if;
  equation
    // the integral: the output changes at the rate k*u
    der(y) = k*u;
    if use_reset then
      connect(reset, local_reset);
      if use_set then
        connect(set, local_set);
      else
        local_set = y_start;
      end if;
      // a rising reset restarts the integral at local_set
      when local_reset then
        reinit(y, local_set);
      end when;
    else
      local_reset = false;
      local_set = 0;
    end if;
  end Integrator;

  block Der "Output the time derivative of the input: y = der(u)"
    extends Interfaces.SISO;
  equation
    y = der(u);
  end Der;

  block Derivative "Approximated derivative: k*s/(T*s + 1), a first-order filtered derivative"
    parameter Real k = 1 "Gain (unit: that of y over that of u)";
    parameter SI.Time T(min=Modelica.Constants.small) = 0.01
      "Time constant of the filter (T > 0; the smaller, the closer to an ideal derivative)";
    parameter Init initType = Init.NoInit "How the block is initialized"
      annotation(Evaluate=true);
    parameter Real x_start = 0 "Initial or guess value of the state";
    parameter Real y_start = 0 "Initial value of the output";
    extends Interfaces.SISO;
    output Real x(start=x_start) "State: the input filtered by 1/(T*s + 1)";
  protected
    parameter Boolean zeroGain = abs(k) < Modelica.Constants.eps "True if the gain is zero";
  initial equation
    if initType == Init.SteadyState then
      der(x) = 0;
    elseif initType == Init.InitialState then
      x = x_start;
    elseif initType == Init.InitialOutput then
      if zeroGain then
        x = u;
      else
        y = y_start;
      end if;
    end if;
  equation
    // x lags u by T; their difference over T approximates der(u)
    if zeroGain then
      der(x) = 0;
      y = 0;
    else
      der(x) = (u - x)/T;
      y = (k/T)*(u - x);
    end if;
  end Derivative;

  block FirstOrder "First-order lag: k/(T*s + 1)"
    parameter Real k = 1 "Gain (unit: that of y over that of u)";
    parameter SI.Time T(start=1) "Time constant";
    parameter Init initType = Init.NoInit "How the block is initialized"
      annotation(Evaluate=true);
    parameter Real y_start = 0 "Initial or guess value of the output (the state)";
    extends Interfaces.SISO(y(start=y_start));
  initial equation
    if initType == Init.SteadyState then
      der(y) = 0;
    elseif initType == Init.InitialState or initType == Init.InitialOutput then
      y = y_start;
    end if;
  equation
    // y approaches k*u with the time constant T
    der(y) = (k*u - y)/T;
  end FirstOrder;

  block SecondOrder "Second-order lag: k/((s/w)^2 + 2*D*(s/w) + 1)"
    parameter Real k = 1 "Gain (unit: that of y over that of u)";
    parameter Real w(unit="rad/s", start=1) "Natural angular frequency";
    parameter Real D(start=1) "Damping ratio";
    parameter Init initType = Init.NoInit "How the block is initialized"
      annotation(Evaluate=true);
    parameter Real y_start = 0 "Initial or guess value of the output (a state)";
    parameter Real yd_start = 0 "Initial or guess value of der(y) (a state)";
    extends Interfaces.SISO(y(start=y_start));
    output Real yd(start=yd_start) "Derivative of the output";
  initial equation
    if initType == Init.SteadyState then
      der(y) = 0;
      der(yd) = 0;
    elseif initType == Init.InitialState then
      y = y_start;
      yd = yd_start;
    elseif initType == Init.InitialOutput then
      y = y_start;
      der(y) = 0;
    end if;
  equation
    // y'' = w^2*(k*u - y) - 2*D*w*y': a damped oscillator driven towards k*u
    der(y) = yd;
    der(yd) = w*(w*(k*u - y) - 2*D*yd);
  end SecondOrder;

  block PI "Proportional-integral block: k*(1 + 1/(T*s))"
    parameter Real k = 1 "Gain (unit: that of y over that of u)";
    parameter SI.Time T(start=1, min=Modelica.Constants.small) "Integral time constant";
    parameter Init initType = Init.NoInit "How the block is initialized"
      annotation(Evaluate=true);
    parameter Real x_start = 0 "Initial or guess value of the state";
    parameter Real y_start = 0 "Initial value of the output";
    extends Interfaces.SISO;
    output Real x(start=x_start) "State: the integral of u over T";
  initial equation
    if initType == Init.SteadyState then
      der(x) = 0;
    elseif initType == Init.InitialState then
      x = x_start;
    elseif initType == Init.InitialOutput then
      y = y_start;
    end if;
  equation
    der(x) = u/T;
    y = k*(x + u);
  end PI;

  block PID "PID controller as a block diagram: k*(1 + 1/(Ti*s) + Td*s/(1 + Td*s/Nd))"
    import Modelica.Blocks.Types.Init;
    extends Interfaces.SISO;
    parameter Real k = 1 "Gain (unit: that of y over that of u)";
    parameter SI.Time Ti(min=Modelica.Constants.small, start=0.5) "Integral time constant";
    parameter SI.Time Td(min=0, start=0.1) "Derivative time constant";
    parameter Real Nd(min=Modelica.Constants.small) = 10
      "Ratio Td/(time constant of the derivative's filter): the larger, the closer to ideal";
    parameter Init initType = Init.InitialState "How the integrator and the derivative are initialized"
      annotation(Evaluate=true);
    parameter Real xi_start = 0 "Initial or guess value of the integrator output";
    parameter Real xd_start = 0 "Initial or guess value of the derivative's state";
    parameter Real y_start = 0 "Initial value of the output";
    constant SI.Time unitTime = 1 "One second, to make the gains dimensionless" annotation(HideResult=true);
    Blocks.Math.Gain P(k=1) "Proportional part";
    Blocks.Continuous.Integrator I(k=unitTime/Ti, y_start=xi_start,
      initType=if initType == Init.SteadyState then Init.SteadyState
        elseif initType == Init.InitialState then Init.InitialState else Init.NoInit)
      "Integral part";
    Blocks.Continuous.Derivative D(k=Td/unitTime, T=max([Td/Nd, 100*Modelica.Constants.eps]),
      x_start=xd_start,
      initType=if initType == Init.SteadyState or initType == Init.InitialOutput then Init.SteadyState
        elseif initType == Init.InitialState then Init.InitialState else Init.NoInit)
      "Derivative part";
    Blocks.Math.Gain Gain(k=k) "Common gain";
    Blocks.Math.Add3 Add "Sum of the three parts";
  initial equation
    if initType == Init.InitialOutput then
      y = y_start;
    end if;
  equation
    // y = k*(P + I + D)(u)
    connect(u, P.u);
    connect(u, I.u);
    connect(u, D.u);
    connect(P.y, Add.u1);
    connect(I.y, Add.u2);
    connect(D.y, Add.u3);
    connect(Add.y, Gain.u);
    connect(Gain.y, y);
  end PID;

  block LimPID
    "PID controller with limited output, anti-windup, set-point weighting and optional feed-forward"
    import Modelica.Blocks.Types.Init;
    import Modelica.Blocks.Types.SimpleController;
    extends Modelica.Blocks.Interfaces.SVcontrol;
    output Real controlError = u_s - u_m "Set point minus measurement";
    parameter .Modelica.Blocks.Types.SimpleController controllerType =
      .Modelica.Blocks.Types.SimpleController.PID "Which parts the controller has"
      annotation(Evaluate=true);
    parameter Real k = 1 "Gain of the controller, non-zero (unit: that of y over that of u_s)";
    parameter SI.Time Ti(min=Modelica.Constants.small) = 0.5 "Integral time constant";
    parameter SI.Time Td(min=0) = 0.1 "Derivative time constant";
    parameter Real yMax(start=1) "Upper limit of the output";
    parameter Real yMin = -yMax "Lower limit of the output";
    parameter Real wp(min=0) = 1 "Weight of the set point in the proportional part (0..1)";
    parameter Real wd(min=0) = 0 "Weight of the set point in the derivative part (0..1)";
    parameter Real Ni(min=100*Modelica.Constants.eps) = 0.9
      "Ni*Ti is the time constant of the anti-windup feedback";
    parameter Real Nd(min=100*Modelica.Constants.eps) = 10
      "Ratio Td/(time constant of the derivative's filter): the larger, the closer to ideal";
    parameter Boolean withFeedForward = false "If true, the feed-forward input u_ff exists"
      annotation(Evaluate=true);
    parameter Real kFF = 1 "Gain of the feed-forward input";
    parameter Init initType = Init.InitialState "How the controller's states are initialized"
      annotation(Evaluate=true);
    parameter Real xi_start = 0 "Initial or guess value of the integrator output";
    parameter Real xd_start = 0 "Initial or guess value of the derivative's state";
    parameter Real y_start = 0 "Initial value of the output (initType = InitialOutput)";
    parameter Modelica.Blocks.Types.LimiterHomotopy homotopyType = Modelica.Blocks.Types.LimiterHomotopy.Linear
      "Simplified model of the limiter for homotopy-based initialization" annotation(Evaluate=true);
    parameter Boolean strict = false "If true, the limits are applied without events (noEvent)"
      annotation(Evaluate=true);
    constant SI.Time unitTime = 1 "One second, to make the gains dimensionless" annotation(HideResult=true);
    Modelica.Blocks.Interfaces.RealInput u_ff if withFeedForward "Feed-forward input";
    Modelica.Blocks.Math.Add addP(k1=wp, k2=-1) "Weighted error of the proportional part";
    Modelica.Blocks.Math.Add addD(k1=wd, k2=-1) if with_D "Weighted error of the derivative part";
    Modelica.Blocks.Math.Gain P(k=1) "Proportional part";
    Modelica.Blocks.Continuous.Integrator I(k=unitTime/Ti, y_start=xi_start,
      initType=if initType == Init.SteadyState then Init.SteadyState
        elseif initType == Init.InitialState then Init.InitialState else Init.NoInit) if with_I
      "Integral part";
    Modelica.Blocks.Continuous.Derivative D(k=Td/unitTime, T=max([Td/Nd, 1.e-14]), x_start=xd_start,
      initType=if initType == Init.SteadyState or initType == Init.InitialOutput then Init.SteadyState
        elseif initType == Init.InitialState then Init.InitialState else Init.NoInit) if with_D
      "Derivative part";
    Modelica.Blocks.Math.Gain gainPID(k=k) "Common gain";
    Modelica.Blocks.Math.Add3 addPID "Sum of the parts";
    Modelica.Blocks.Math.Add3 addI(k2=-1) if with_I "Error plus anti-windup feedback, integrated";
    Modelica.Blocks.Math.Add addSat(k1=+1, k2=-1) if with_I "How far the limiter cuts the output";
    Modelica.Blocks.Math.Gain gainTrack(k=1/(k*Ni)) if with_I "Gain of the anti-windup feedback";
    Modelica.Blocks.Nonlinear.Limiter limiter(uMax=yMax, uMin=yMin, strict=strict,
      homotopyType=homotopyType) "Limits the output to [yMin, yMax]";
  protected
    parameter Boolean with_I = controllerType == SimpleController.PI or controllerType == SimpleController.PID
      "True if the controller has an integral part" annotation(Evaluate=true, HideResult=true);
    parameter Boolean with_D = controllerType == SimpleController.PD or controllerType == SimpleController.PID
      "True if the controller has a derivative part" annotation(Evaluate=true, HideResult=true);
  public
    Modelica.Blocks.Sources.Constant Dzero(k=0) if not with_D "Zero in place of the derivative part";
    Modelica.Blocks.Sources.Constant Izero(k=0) if not with_I "Zero in place of the integral part";
    Modelica.Blocks.Sources.Constant FFzero(k=0) if not withFeedForward "Zero in place of the feed-forward";
    Modelica.Blocks.Math.Add addFF(k1=1, k2=kFF) "Controller output plus feed-forward";
  initial equation
    if initType == Init.InitialOutput then
      gainPID.y = y_start;
    end if;
  equation
    assert(abs(k) >= Modelica.Constants.small, "LimPID: the gain k must be non-zero");
    assert(initType <> Init.InitialOutput or (y_start >= yMin and y_start <= yMax),
      "LimPID: y_start is outside [yMin, yMax]");
    // proportional part: k*(wp*u_s - u_m)
    connect(u_s, addP.u1);
    connect(u_m, addP.u2);
    connect(addP.y, P.u);
    connect(P.y, addPID.u1);
    // derivative part: k*D(wd*u_s - u_m), or zero
    connect(u_s, addD.u1);
    connect(u_m, addD.u2);
    connect(addD.y, D.u);
    connect(D.y, addPID.u2);
    connect(Dzero.y, addPID.u2);
    // integral part: k*I(u_s - u_m + (limited - unlimited)/(k*Ni)), or zero; the feedback of
    // what the limiter cuts off stops the integral from winding up while the output is limited
    connect(u_s, addI.u1);
    connect(u_m, addI.u2);
    connect(gainTrack.y, addI.u3);
    connect(addI.y, I.u);
    connect(I.y, addPID.u3);
    connect(Izero.y, addPID.u3);
    connect(limiter.y, addSat.u1);
    connect(limiter.u, addSat.u2);
    connect(addSat.y, gainTrack.u);
    // common gain, feed-forward, limiter
    connect(addPID.y, gainPID.u);
    connect(gainPID.y, addFF.u1);
    connect(u_ff, addFF.u2);
    connect(FFzero.y, addFF.u2);
    connect(addFF.y, limiter.u);
    connect(limiter.y, y);
  end LimPID;

  block TransferFunction "Linear transfer function b(s)/a(s), in controller canonical form"
    extends Interfaces.SISO;
    parameter Real b[:] = {1} "Numerator coefficients, highest power of s first";
    parameter Real a[:] = {1} "Denominator coefficients, highest power of s first";
    parameter Modelica.Blocks.Types.Init initType = Modelica.Blocks.Types.Init.NoInit
      "How the block is initialized" annotation(Evaluate=true);
    parameter Real x_start[size(a, 1) - 1] = zeros(nx) "Initial or guess values of the states";
    parameter Real y_start = 0 "Initial value of the output (the other states in steady state)";
    output Real x[size(a, 1) - 1](start=x_start) "States (controller canonical form)";
  protected
    parameter Integer na = size(a, 1) "Number of denominator coefficients";
    parameter Integer nb = size(b, 1) "Number of numerator coefficients";
    parameter Integer nx = size(a, 1) - 1 "Order of the system";
    // numerator padded with zeros in front to the length of the denominator
    parameter Real bb[na] = cat(1, zeros(max(0, na - nb)), b) "Numerator, na coefficients";
    parameter Real d = bb[1]/a[1] "Direct feed-through of u to y";
  initial equation
    if initType == Modelica.Blocks.Types.Init.SteadyState then
      der(x) = zeros(nx);
    elseif initType == Modelica.Blocks.Types.Init.InitialState then
      x = x_start;
    elseif initType == Modelica.Blocks.Types.Init.InitialOutput then
      y = y_start;
      der(x[1:nx - 1]) = zeros(nx - 1);
    end if;
  equation
    if nx == 0 then
      y = d*u;
    else
      // a[1]*der(x[1]) = u - a[2:na]*x: x[i+1] = der(x[i]) form a chain of integrators
      der(x[1]) = (u - a[2:na]*x)/a[1];
      der(x[2:nx]) = x[1:nx - 1];
      y = (bb[2:na] - d*a[2:na])*x + d*u;
    end if;
  end TransferFunction;

  block CriticalDamping "Filter of order n with critical damping (n equal real poles)"
    import Modelica.Blocks.Types.Init;
    extends Modelica.Blocks.Interfaces.SISO;
    parameter Integer n = 2 "Order of the filter";
    parameter SI.Frequency f(start=1) "Cut-off frequency";
    parameter Boolean normalized = true
      "If true, the gain at f is 1/sqrt(2) (-3 dB); else every stage has its pole at 2*pi*f";
    parameter Modelica.Blocks.Types.Init initType = Modelica.Blocks.Types.Init.NoInit
      "How the block is initialized" annotation(Evaluate=true);
    parameter Real x_start[n] = zeros(n) "Initial or guess values of the states";
    parameter Real y_start = 0.0 "Initial value of the output (the other states in steady state)";
    output Real x[n](start=x_start) "Outputs of the n first-order stages";
  protected
    // |1/(j*w_f/w + 1)^n| = 1/sqrt(2) at the cut-off w_f = 2*pi*f gives w = w_f/alpha
    parameter Real alpha = if normalized then sqrt(2^(1/n) - 1) else 1.0
      "Correction of the stage frequency for a -3 dB gain at f";
    parameter Real w = 2*Modelica.Constants.pi*f/alpha "Angular frequency of each stage, rad/s";
  initial equation
    if initType == Init.SteadyState then
      der(x) = zeros(n);
    elseif initType == Init.InitialState then
      x = x_start;
    elseif initType == Init.InitialOutput then
      y = y_start;
      der(x[1:n - 1]) = zeros(n - 1);
    end if;
  equation
    // n identical first-order lags in series, each with the pole -w
    der(x[1]) = w*(u - x[1]);
    for i in 2:n loop
      der(x[i]) = w*(x[i - 1] - x[i]);
    end for;
    y = x[n];
  end CriticalDamping;

  annotation(Documentation(info="<html><p>Blocks with continuous states. Each has an
<code>initType</code> (Modelica.Blocks.Types.Init) choosing its initial equations.</p></html>"));
end Continuous;
