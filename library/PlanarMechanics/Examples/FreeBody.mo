within PlanarMechanics.Examples;
model FreeBody "A body thrown in the gravity field: a parabola, turning at constant speed"
  extends Modelica.Icons.Example;
  inner PlanarMechanics.PlanarWorld planarWorld "Gravity g = {0, -9.81}";
  PlanarMechanics.Parts.Body body(
    m=1, I=0.1,
    r(each fixed=true, start={0, 0}),
    v(each fixed=true, start={1, 5}),
    phi(fixed=true, start=0),
    w(fixed=true, start=10)) "Free body, thrown up and to the right while spinning";
  annotation(experiment(StopTime=1, Interval=0.01),
    Documentation(info="<html><p>No force but gravity: r(t) = r0 + v0 t + g t<sup>2</sup>/2
and phi(t) = phi0 + w0 t.</p></html>"));
end FreeBody;
