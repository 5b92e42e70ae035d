within Modelica.Blocks;
package Sources "Signal sources (time functions)"
  extends Modelica.Icons.SourcesPackage;
  import Modelica.Constants.pi;
  import Modelica.Constants.eps;

  block ContinuousClock "Output y = offset + (time - startTime) from startTime on, offset before"
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    // the time elapsed since startTime, shifted by offset
    y = offset + (if time < startTime then 0 else time - startTime);
  end ContinuousClock;

  block Constant "Output y = k"
    parameter Real k(start=1) "Constant value of the output";
    extends Modelica.Blocks.Interfaces.SO;
  equation
    y = k;
  end Constant;

  block Step "Output y = offset, and offset + height from startTime on"
    parameter Real height = 1 "Size of the step";
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    y = offset + (if time < startTime then 0 else height);
  end Step;

  block Ramp "Linear rise by height during duration, starting at startTime"
    parameter Real height = 1 "Total rise of the ramp";
    parameter SI.Time duration(min=0.0, start=2) "Time the rise takes";
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    y = offset + (if time < startTime then 0
      elseif time < startTime + duration then (time - startTime)*height/duration
      else height);
  end Ramp;

  block Sine "Sine wave: y = offset + amplitude*sin(2*pi*f*(time - startTime) + phase) after startTime"
    parameter Real amplitude = 1 "Amplitude of the sine";
    parameter SI.Frequency f(start=1) "Frequency of the sine";
    parameter SI.Angle phase = 0 "Phase at startTime";
    parameter Boolean continuous = false
      "If true, y is continuous at startTime (offset + amplitude*sin(phase) before it)"
      annotation(Evaluate=true);
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    if continuous then
      y = offset + amplitude*smooth(0, if time < startTime then Modelica.Math.sin(phase)
        else Modelica.Math.sin(2*pi*f*(time - startTime) + phase));
    else
      y = offset + (if time < startTime then 0
        else amplitude*Modelica.Math.sin(2*pi*f*(time - startTime) + phase));
    end if;
  end Sine;

  block Cosine "Cosine wave: y = offset + amplitude*cos(2*pi*f*(time - startTime) + phase) after startTime"
    parameter Real amplitude = 1 "Amplitude of the cosine";
    parameter SI.Frequency f(start=1) "Frequency of the cosine";
    parameter SI.Angle phase = 0 "Phase at startTime";
    parameter Boolean continuous = false
      "If true, y is continuous at startTime (offset + amplitude*cos(phase) before it)"
      annotation(Evaluate=true);
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    if continuous then
      y = offset + amplitude*smooth(0, if time < startTime then Modelica.Math.cos(phase)
        else Modelica.Math.cos(2*pi*f*(time - startTime) + phase));
    else
      y = offset + (if time < startTime then 0
        else amplitude*Modelica.Math.cos(2*pi*f*(time - startTime) + phase));
    end if;
  end Cosine;

  block ExpSine "Exponentially damped sine wave"
    parameter Real amplitude = 1 "Amplitude at startTime";
    parameter SI.Frequency f(start=2) "Frequency of the sine";
    parameter SI.Angle phase = 0 "Phase at startTime";
    parameter SI.Damping damping(start=1) "Decay rate of the envelope";
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    // a sine whose envelope amplitude*exp(-damping*t) decays from startTime on
    y = offset + (if time < startTime then 0
      else amplitude*Modelica.Math.exp(-(time - startTime)*damping)*Modelica.Math.sin(2*pi*f*(time - startTime) + phase));
  end ExpSine;

  block Sinc "Cardinal sine: y = offset + amplitude*sin(x)/x with x = 2*pi*f*(time - startTime)"
    parameter Real amplitude = 1 "Value of y - offset at startTime";
    parameter SI.Frequency f(start=1) "Frequency of the sine";
    parameter Boolean continuous = false
      "If true, y = offset + amplitude before startTime (continuous and smooth there)"
      annotation(Evaluate=true);
    extends Modelica.Blocks.Interfaces.SignalSource;
  protected
    SI.Angle x = 2*pi*f*(time - startTime) "Scaled time since startTime";
  equation
    // sin(x)/x tends to 1 at x = 0: the quotient is replaced by its limit near there
    if continuous then
      y = offset + amplitude*smooth(1, if time < startTime then 1
        else (if noEvent(abs(x) < eps) then 1 else Modelica.Math.sin(x)/x));
    else
      y = offset + (if time < startTime then 0
        else amplitude*(if noEvent(abs(x) < eps) then 1 else Modelica.Math.sin(x)/x));
    end if;
  end Sinc;

  block Pulse "Periodic rectangular pulses: amplitude during width % of each period"
    parameter Real amplitude = 1 "Height of the pulses";
    parameter Real width(final min=Modelica.Constants.small, final max=100) = 50
      "Duration of a pulse, in % of the period";
    parameter SI.Time period(final min=Modelica.Constants.small, start=1) "Time from one pulse to the next";
    parameter Integer nperiod = -1 "Number of pulses (< 0: infinitely many)";
    extends Modelica.Blocks.Interfaces.SignalSource;
  protected
    SI.Time T_width = period*width/100 "Duration of a pulse";
    Integer count "Number of whole periods since startTime";
    SI.Time T_start "Time at which the current period began";
  equation
    // a new period begins each time (time - startTime)/period passes an integer (an event)
    count = integer((time - startTime)/period);
    T_start = startTime + count*period;
    // high in the first T_width of a period, while pulses remain
    y = offset + (if time < startTime or nperiod == 0 or (nperiod > 0 and count >= nperiod) then 0
      elseif time < T_start + T_width then amplitude else 0);
  end Pulse;

  block Trapezoid "Periodic trapezoid: rise, stay high, fall, stay low"
    parameter Real amplitude = 1 "Height of the trapezoid";
    parameter SI.Time rising(final min=0) = 0 "Duration of the rising edge";
    parameter SI.Time width(final min=0) = 0.5 "Duration at the high value";
    parameter SI.Time falling(final min=0) = 0 "Duration of the falling edge";
    parameter SI.Time period(final min=Modelica.Constants.small, start=1) "Time from one trapezoid to the next";
    parameter Integer nperiod = -1 "Number of periods (< 0: infinitely many)";
    extends Modelica.Blocks.Interfaces.SignalSource;
  protected
    parameter SI.Time T_rising = rising "End of the rising edge, from the start of a period";
    parameter SI.Time T_width = T_rising + width "End of the high phase, from the start of a period";
    parameter SI.Time T_falling = T_width + falling "End of the falling edge, from the start of a period";
    Integer count "Number of whole periods since startTime";
    SI.Time T_start "Time at which the current period began";
  equation
    // a new period begins each time (time - startTime)/period passes an integer (an event)
    count = integer((time - startTime)/period);
    T_start = startTime + count*period;
    // linear edges between 0 and amplitude, piecewise in the time since T_start
    y = offset + (if time < startTime or nperiod == 0 or (nperiod > 0 and count >= nperiod) then 0
      elseif time < T_start + T_rising then amplitude*(time - T_start)/T_rising
      elseif time < T_start + T_width then amplitude
      elseif time < T_start + T_falling then amplitude*(T_start + T_falling - time)/(T_falling - T_width)
      else 0);
  end Trapezoid;

  block KinematicPTP "Acceleration of a point-to-point move, as fast as velocity and acceleration limits allow"
    parameter Real deltaq[:] = {1} "Distance to move, per axis";
    parameter Real qd_max[:](each final min=Modelica.Constants.small) = {1}
      "Largest speed, per axis (one value: the same for all)";
    parameter Real qdd_max[:](each final min=Modelica.Constants.small) = {1}
      "Largest acceleration, per axis (one value: the same for all)";
    parameter SI.Time startTime = 0 "Time at which the move starts";
    extends Modelica.Blocks.Interfaces.MO(final nout=max([size(deltaq, 1); size(qd_max, 1); size(qdd_max, 1)]));
  protected
    // the axes move along one path q = q0 + p_deltaq*s, s from 0 to 1, so that all arrive together
    parameter Real p_deltaq[nout] = if size(deltaq, 1) == 1 then fill(deltaq[1], nout) else deltaq
      "Distance per axis";
    parameter Real p_qd_max[nout] = if size(qd_max, 1) == 1 then fill(qd_max[1], nout) else qd_max
      "Speed limit per axis";
    parameter Real p_qdd_max[nout] = if size(qdd_max, 1) == 1 then fill(qdd_max[1], nout) else qdd_max
      "Acceleration limit per axis";
    // the limits on ds/dt and d2s/dt2 are set by the axis that is most constrained
    parameter Real sd_max = 1/max(abs(p_deltaq[i])/p_qd_max[i] for i in 1:nout)
      "Largest speed of the path parameter, 1/s";
    parameter Real sdd_max = 1/max(abs(p_deltaq[i])/p_qdd_max[i] for i in 1:nout)
      "Largest acceleration of the path parameter, 1/s2";
    // bang-coast-bang: accelerate, coast at sd_max (if s reaches 1/2 later than sd_max), brake
    parameter Boolean noWphase = sd_max*sd_max/sdd_max >= 1
      "True if the speed limit is never reached (no constant-speed phase)";
    parameter SI.Time Ta = if noWphase then sqrt(1/sdd_max) else sd_max/sdd_max
      "Duration of the acceleration (and of the braking) phase";
    parameter SI.Time Tv = if noWphase then 0 else 1/sd_max - Ta "Duration of the constant-speed phase";
    parameter SI.Time Te = 2*Ta + Tv "Duration of the move";
    Real sdd "Acceleration of the path parameter, 1/s2";
  equation
    sdd = if time < startTime then 0
      elseif time < startTime + Ta then sdd_max
      elseif time < startTime + Ta + Tv then 0
      elseif time < startTime + Te then -sdd_max
      else 0;
    // each axis accelerates in proportion to its distance
    y = p_deltaq*sdd;
  end KinematicPTP;

  block CombiTimeTable "Table look-up in time: constant, linear or spline interpolation, from a matrix or a file"
    extends Modelica.Blocks.Interfaces.MO(final nout = max(size(columns, 1), size(offset, 1)));
    parameter Boolean tableOnFile = false "= true: the table is read from fileName";
    parameter Real table[:, :] = fill(0.0, 0, 2) "Time in the first column, the values in the others";
    parameter String tableName = "NoName" "Name of the table in the file";
    parameter String fileName = "NoName" "File of the table (text format #1, or CSV)";
    parameter String delimiter = "," "Column separator of a CSV file";
    parameter Integer nHeaderLines = 0 "Lines before the values in a CSV file";
    parameter Boolean verboseRead = true "Unused: pml prints nothing when it reads a file";
    parameter Integer columns[:] = 2:size(table, 2) "The columns of the table that are outputs";
    parameter Modelica.Blocks.Types.Smoothness smoothness = Modelica.Blocks.Types.Smoothness.LinearSegments
      "How the table is interpolated";
    parameter Modelica.Blocks.Types.Extrapolation extrapolation = Modelica.Blocks.Types.Extrapolation.LastTwoPoints
      "How the table is continued before its first and after its last time";
    parameter SI.Time timeScale(min = Modelica.Constants.eps) = 1 "Unit of the first column, in s";
    parameter Real offset[:] = {0} "Added to the outputs (one for all, or one each)";
    parameter SI.Time startTime = 0 "Before it the outputs are the offsets";
    parameter SI.Time shiftTime = startTime "Time at which the table's first column starts";
    parameter Modelica.Blocks.Types.TimeEvents timeEvents = Modelica.Blocks.Types.TimeEvents.Always
      "Time events at the table's time points (linear segments; constant segments always have them)";
    parameter Boolean verboseExtrapolation = false "Unused: pml gives no extrapolation warnings";
    final parameter SI.Time t_min = t_minScaled*timeScale "First time of the table";
    final parameter SI.Time t_max = t_maxScaled*timeScale "Last time of the table";
    final parameter Real t_minScaled = Modelica.Blocks.Tables.Internal.getTimeTableTmin(tableID)
      "First time of the table, in its own unit";
    final parameter Real t_maxScaled = Modelica.Blocks.Tables.Internal.getTimeTableTmax(tableID)
      "Last time of the table, in its own unit";
  protected
    final parameter Real p_offset[nout] = if size(offset, 1) == 1 then fill(offset[1], nout) else offset
      "The offset of each output";
    parameter Modelica.Blocks.Types.ExternalCombiTimeTable tableID = Modelica.Blocks.Types.ExternalCombiTimeTable(
      if tableOnFile then tableName else "NoName", if tableOnFile then fileName else "NoName",
      table, startTime/timeScale, columns, smoothness, extrapolation, shiftTime/timeScale,
      if smoothness == Modelica.Blocks.Types.Smoothness.LinearSegments then timeEvents
      elseif smoothness == Modelica.Blocks.Types.Smoothness.ConstantSegments then Modelica.Blocks.Types.TimeEvents.Always
      else Modelica.Blocks.Types.TimeEvents.NoTimeEvents,
      verboseRead, delimiter, nHeaderLines) "The table, built before the run";
    discrete SI.Time nextTimeEvent(start = 0, fixed = true) "The next time event of the table";
    discrete Real nextTimeEventScaled(start = 0, fixed = true) "The same, in the table's unit";
    Real timeScaled "Time in the table's unit";
  equation
    timeScaled = time/timeScale;
    // at each time event the next one is asked for; between two events the table's value
    // comes from the interval that ends at the next one
    when {time >= pre(nextTimeEvent), initial()} then
      nextTimeEventScaled = Modelica.Blocks.Tables.Internal.getNextTimeEvent(tableID, timeScaled);
      nextTimeEvent = if nextTimeEventScaled < Modelica.Constants.inf then nextTimeEventScaled*timeScale
        else Modelica.Constants.inf;
    end when;
    for i in 1:nout loop
      y[i] = p_offset[i] + Modelica.Blocks.Tables.Internal.getTimeTableValue(tableID, i, timeScaled,
        nextTimeEventScaled, pre(nextTimeEventScaled));
    end for;
    annotation(Documentation(info="<html><p>The outputs interpolate the columns
<code>columns</code> of the table in time (the first column, in units of
<code>timeScale</code> seconds, starting at <code>shiftTime</code>), plus
<code>offset</code>; before <code>startTime</code> they are the offsets.
<code>smoothness</code> and <code>extrapolation</code> are those of
Modelica.Blocks.Tables.CombiTable1Ds. A time given twice is a jump. Linear segments make
time events where <code>timeEvents</code> says, constant segments at every time point, the
splines none: between two events each output is one smooth function of time.</p></html>"));
  end CombiTimeTable;

  block BooleanConstant "Output y = k (Boolean)"
    parameter Boolean k = true "Constant value of the output";
    extends Modelica.Blocks.Interfaces.partialBooleanSource;
  equation
    y = k;
  end BooleanConstant;

  block BooleanStep "Output y = startValue before startTime and not startValue from startTime on"
    parameter SI.Time startTime = 0 "Time at which y switches";
    parameter Boolean startValue = false "Value of y before startTime";
    extends Modelica.Blocks.Interfaces.partialBooleanSource;
  equation
    y = if time >= startTime then not startValue else startValue;
  end BooleanStep;

  annotation(Documentation(info="<html><p>Sources of time signals. Sources extending
<code>SignalSource</code> output <code>offset</code> before <code>startTime</code>.</p></html>"));
end Sources;
