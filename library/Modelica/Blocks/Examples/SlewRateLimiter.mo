within Modelica.Blocks.Examples;
model SlewRateLimiter "A position step smoothed by limiting first its velocity, then its acceleration"
  extends Modelica.Icons.Example;
  parameter SI.Velocity vMax = 2 "Largest velocity";
  parameter SI.Acceleration aMax = 20 "Largest acceleration";
  SI.Position s = positionStep.y "Position demanded (a step)";
  SI.Position sSmoothed = positionSmoothed.y "Position after both limiters";
  SI.Velocity vLimited = limit_a.y "Velocity after both limiters";
  SI.Acceleration aLimited = a.y "Acceleration after both limiters";
  Modelica.Blocks.Sources.Step positionStep(startTime=0.1) "Position step of 1 m at 0.1 s";
  Modelica.Blocks.Nonlinear.SlewRateLimiter limit_v(
    initType=Modelica.Blocks.Types.Init.InitialOutput,
    Rising=vMax,
    y_start=positionStep.offset,
    Td=0.0001) "Position with its rate (velocity) limited";
  Modelica.Blocks.Continuous.Der v "Velocity of the rate-limited position";
  Modelica.Blocks.Nonlinear.SlewRateLimiter limit_a(
    initType=Modelica.Blocks.Types.Init.InitialOutput,
    y_start=0,
    Rising=20,
    Td=0.0001) "Velocity with its rate (acceleration) limited";
  Modelica.Blocks.Continuous.Integrator positionSmoothed(
    k=1,
    initType=Modelica.Blocks.Types.Init.InitialOutput,
    y_start=positionStep.offset) "Position from the limited velocity";
  Modelica.Blocks.Continuous.Der a "Acceleration of the limited velocity";
equation
  connect(positionStep.y, limit_v.u);
  connect(limit_v.y, v.u);
  connect(v.y, limit_a.u);
  connect(limit_a.y, positionSmoothed.u);
  connect(limit_a.y, a.u);
  annotation(experiment(StopTime=1.0, Interval=0.001));
end SlewRateLimiter;
