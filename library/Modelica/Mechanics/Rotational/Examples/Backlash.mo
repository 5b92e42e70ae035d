within Modelica.Mechanics.Rotational.Examples;
model Backlash "Three pendulum-like oscillators: a spring-damper and the two elasto-backlash elements"
  extends Modelica.Icons.Example;
  Modelica.Mechanics.Rotational.Components.Fixed fixed1 "Ground of the spring-damper oscillator";
  Modelica.Mechanics.Rotational.Components.SpringDamper springDamper(c=20E3, d=50, phi_nominal=1)
    "Spring-damper without backlash";
  Modelica.Mechanics.Rotational.Components.Inertia inertia1(J=5, w(fixed=true, start=0),
    phi(fixed=true, displayUnit="deg", start=1.570796326794897)) "Inertia deflected by 90 deg";
  Modelica.Mechanics.Rotational.Components.Fixed fixed2 "Ground of the ElastoBacklash oscillator";
  Modelica.Mechanics.Rotational.Components.ElastoBacklash elastoBacklash(c=20E3, d=50,
    b(displayUnit="deg") = 0.7853981633974483, phi_nominal=1) "Spring-damper with 45 deg backlash";
  Modelica.Mechanics.Rotational.Components.Inertia inertia2(J=5, w(fixed=true, start=0),
    phi(fixed=true, start=1.570796326794897, displayUnit="deg")) "Inertia deflected by 90 deg";
  Modelica.Mechanics.Rotational.Components.Fixed fixed3 "Ground of the ElastoBacklash2 oscillator";
  Modelica.Mechanics.Rotational.Components.ElastoBacklash2 elastoBacklash2(c=20E3, d=50,
    phi_nominal=1, b(displayUnit="deg") = 0.78539816339745) "Spring-damper with 45 deg backlash";
  Modelica.Mechanics.Rotational.Components.Inertia inertia3(J=5, w(fixed=true, start=0),
    phi(fixed=true, start=1.570796326794897, displayUnit="deg")) "Inertia deflected by 90 deg";
equation
  connect(fixed1.flange, springDamper.flange_a);
  connect(springDamper.flange_b, inertia1.flange_a);
  connect(fixed2.flange, elastoBacklash.flange_a);
  connect(elastoBacklash.flange_b, inertia2.flange_a);
  connect(fixed3.flange, elastoBacklash2.flange_a);
  connect(elastoBacklash2.flange_b, inertia3.flange_a);
  annotation(experiment(StopTime=1.0, Interval=0.001),
    Documentation(info="<html><p>Each inertia starts deflected by 90 deg and oscillates about its fixed
flange; with backlash the inertia swings freely through the 45 deg band between contacts.</p></html>"));
end Backlash;
