within Modelica.Blocks.Examples;
model CompareSincExpSine "Sinc signal next to two exponentially damped sines"
  extends Modelica.Icons.Example;
  Sources.Sinc sinc(f=5) "sin(x)/x with x = 2*pi*5*time";
  Sources.ExpSine expSine1(f=5, damping=5) "Damped sine starting at phase 0";
  Sources.ExpSine expSine2(f=5, phase=Modelica.Constants.pi/2, damping=5)
    "Damped sine starting at phase pi/2 (a damped cosine)";
  annotation(experiment(StopTime=1.0, Interval=0.0001));
end CompareSincExpSine;
