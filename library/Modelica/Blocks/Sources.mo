within Modelica.Blocks;
package Sources "Signal sources (time functions)"
  extends Modelica.Icons.SourcesPackage;
  import Modelica.Constants.pi;
  import Modelica.Constants.eps;

  block Clock "Output y = offset + (time - startTime) after startTime"
    parameter Real offset = 0 "Value of y before startTime";
    parameter SI.Time startTime = 0 "Time at which the clock starts";
    extends Modelica.Blocks.Interfaces.SO;
  equation
    y = offset + (if time < startTime then 0 else time - startTime);
  end Clock;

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
    parameter Boolean continuous = false
      "If true, y is continuous at startTime (offset + amplitude*sin(phase) before it)"
      annotation(Evaluate=true);
    extends Modelica.Blocks.Interfaces.SignalSource;
  equation
    if continuous then
      y = offset + amplitude*smooth(0, if time < startTime then Modelica.Math.sin(phase)
        else Modelica.Math.exp(-(time - startTime)*damping)*Modelica.Math.sin(2*pi*f*(time - startTime) + phase));
    else
      y = offset + (if time < startTime then 0
        else amplitude*Modelica.Math.exp(-(time - startTime)*damping)*Modelica.Math.sin(2*pi*f*(time - startTime) + phase));
    end if;
  end ExpSine;

  block Sinc "Cardinal sine: y = offset + amplitude*sin(x)/x with x = 2*pi*f*(time - startTime)"
    parameter Real amplitude = 1 "Value of y - offset at startTime";
    parameter SI.Frequency f(start=1) "Frequency of the sine";
    extends Modelica.Blocks.Interfaces.SignalSource;
  protected
    Real x = 2*pi*f*(time - startTime) "Scaled time since startTime";
  equation
    y = offset + (if time < startTime then 0
      else amplitude*(if noEvent(abs(x) < eps) then 1 else Modelica.Math.sin(x)/x));
  end Sinc;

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
