within Modelica.Mechanics.Translational.Examples;
model ElastoGap "Mass between two ElastoGaps compared with a mass between two SpringDampers"
  extends Modelica.Icons.Example;

  // Both masses start at s = 2 m, at rest, between two rods that end at -2 m and +2 m.
  // mass1 hangs between two spring-dampers (unstretched 1 m each) that always act on it;
  // mass2 sits between two elastic gaps (unstretched 1.5 m): elastoGap1 lifts off for
  // s > -0.5 m, elastoGap2 for s < 0.5 m, so mass2 moves freely in between.
  Modelica.Mechanics.Translational.Components.Fixed fixed "Centre point";
  Modelica.Mechanics.Translational.Components.Rod rod1(L=2) "Left rod, from -2 m to the centre";
  Modelica.Mechanics.Translational.Components.Rod rod2(L=2) "Right rod, from the centre to +2 m";
  Modelica.Mechanics.Translational.Components.SpringDamper springDamper1(
    c=10,
    s_rel0=1,
    s_rel(fixed=false, start=1),
    d=1.5) "Left spring-damper of mass1";
  Modelica.Mechanics.Translational.Components.SpringDamper springDamper2(
    c=10,
    s_rel0=1,
    s_rel(fixed=false, start=1),
    d=1.5) "Right spring-damper of mass1";
  Modelica.Mechanics.Translational.Components.Mass mass1(
    s(fixed=true, start=2),
    L=0,
    m=1,
    v(fixed=true)) "Mass always coupled to both walls";
  Modelica.Mechanics.Translational.Components.ElastoGap elastoGap1(
    c=10,
    s_rel(fixed=false, start=1.5),
    s_rel0=1.5,
    d=1.5) "Left elastic gap of mass2";
  Modelica.Mechanics.Translational.Components.ElastoGap elastoGap2(
    c=10,
    s_rel(fixed=false, start=1.5),
    s_rel0=1.5,
    d=1.5) "Right elastic gap of mass2";
  Modelica.Mechanics.Translational.Components.Mass mass2(
    s(fixed=true, start=2),
    L=0,
    m=1,
    v(fixed=true)) "Mass that touches a wall only through a closed gap";
  parameter SI.TranslationalDampingConstant d=1.5 "Damping constant";
equation
  connect(rod1.flange_b, fixed.flange);
  connect(fixed.flange, rod2.flange_a);
  connect(springDamper1.flange_a, rod1.flange_a);
  connect(springDamper2.flange_b, rod2.flange_b);
  connect(springDamper1.flange_b, mass1.flange_a);
  connect(mass1.flange_b, springDamper2.flange_a);
  connect(rod1.flange_a, elastoGap1.flange_a);
  connect(rod2.flange_b, elastoGap2.flange_b);
  connect(elastoGap1.flange_b, mass2.flange_a);
  connect(mass2.flange_b, elastoGap2.flange_a);
  annotation(experiment(StopTime=5, Interval=0.01),
    Documentation(info="<html><p>The elastic gaps change the eigenfrequency: mass1 is moved by both
spring-damper forces all the time, mass2 only while one of the gaps is closed (s &lt; -0.5 m or
s &gt; 0.5 m). Compare mass1.s with mass2.s and mass1.v with mass2.v.</p></html>"));
end ElastoGap;
