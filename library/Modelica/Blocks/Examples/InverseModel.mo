within Modelica.Blocks.Examples;
model InverseModel "Inverse of a first-order lag, built by connecting it backwards"
  extends Modelica.Icons.Example;
  Continuous.FirstOrder firstOrder1(
    k=1,
    T=0.3,
    initType=Modelica.Blocks.Types.Init.SteadyState)
    "Plant model, used inversely: its output is given, its input computed";
  Sources.Sine sine(
    f=2,
    offset=1,
    startTime=0.2) "Desired output of the plant";
  Math.InverseBlockConstraints inverseBlockConstraints "Makes firstOrder1 an inverse model";
  Continuous.FirstOrder firstOrder2(
    k=1,
    T=0.3,
    initType=Modelica.Blocks.Types.Init.SteadyState)
    "Plant, driven by the input the inverse model computed";
  Math.Feedback feedback "Plant output minus desired output (zero up to the filter's lag)";
  Continuous.CriticalDamping criticalDamping(n=1, f=50*sine.f)
    "Filter that makes the desired output differentiable once, as the inverse needs";
equation
  connect(firstOrder1.y, inverseBlockConstraints.u2);
  connect(inverseBlockConstraints.y2, firstOrder1.u);
  connect(firstOrder2.y, feedback.u1);
  connect(sine.y, criticalDamping.u);
  connect(criticalDamping.y, inverseBlockConstraints.u1);
  connect(sine.y, feedback.u2);
  connect(inverseBlockConstraints.y1, firstOrder2.u);
  annotation(experiment(StopTime=1.0));
end InverseModel;
