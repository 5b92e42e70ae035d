within Modelica.Electrical.Analog.Sources;
model CosineVoltageVariableFrequencyAndAmplitude
  "Voltage source: offset + V*cos(phi) with der(phi) = 2*pi*f, amplitude V and frequency f as inputs or parameters"
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
  import Modelica.Constants.pi;
  parameter Boolean useConstantAmplitude = false "If true, the amplitude is the parameter constantAmplitude"
    annotation(Evaluate=true);
  parameter SI.Voltage constantAmplitude = 1 "Amplitude used if useConstantAmplitude = true";
  parameter Boolean useConstantFrequency = false "If true, the frequency is the parameter constantFrequency"
    annotation(Evaluate=true);
  parameter SI.Frequency constantFrequency = 1 "Frequency used if useConstantFrequency = true";
  parameter SI.Voltage offset = 0 "Voltage offset";
  SI.Angle phi(start=0) "Phase angle, the integral of 2*pi*f";
  Modelica.Blocks.Interfaces.RealInput V(unit="V") if not useConstantAmplitude "Amplitude";
  Modelica.Blocks.Interfaces.RealInput f(unit="Hz") if not useConstantFrequency "Frequency";
protected
  // Amplitude and frequency as used, fed by the input or by a constant block: a conditional
  // connector may only be connected, never used in an equation (Modelica spec 4.4.5).
  Modelica.Blocks.Interfaces.RealInput V_internal(unit="V") "Amplitude as used";
  Modelica.Blocks.Interfaces.RealInput f_internal(unit="Hz") "Frequency as used";
  Modelica.Blocks.Sources.Constant V_constant(final k=constantAmplitude) if useConstantAmplitude
    "Constant amplitude";
  Modelica.Blocks.Sources.Constant f_constant(final k=constantFrequency) if useConstantFrequency
    "Constant frequency";
equation
  // the phase advances with the instantaneous frequency, so that a varying f gives no jumps
  der(phi) = 2*pi*f_internal;
  // source voltage
  v = offset + V_internal*Modelica.Math.cos(phi);
  connect(V, V_internal);
  connect(f, f_internal);
  connect(V_constant.y, V_internal);
  connect(f_constant.y, f_internal);
end CosineVoltageVariableFrequencyAndAmplitude;
