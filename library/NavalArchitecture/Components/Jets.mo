within NavalArchitecture.Components;
package Jets "Water jets: momentum thrust of a nozzle jet driven by a pump on the shaft (the paper's alternative thruster)"
  extends Modelica.Icons.VariantsPackage;

  package Records "Water-jet data"
    extends Modelica.Icons.Package;

    partial record JetData "Parameters of a water jet"
      extends Interfaces.ComponentData;
      parameter SI.Area A_nozzle "Nozzle area";
      parameter Real k_jet(unit = "m/rad") "Jet velocity per shaft speed (pump law v_jet = k_jet w)";
      parameter SI.Efficiency eta_pump "Pump efficiency (shaft power to jet power)";
    end JetData;

    record Jet37 "37 mm nozzle hobby water jet"
      extends JetData(m = 0.35, length = 0.2, width = 0.06, height = 0.06, cost = 80,
        A_nozzle = 1.1e-3, k_jet = 0.0046, eta_pump = 0.7,
        source = "Chosen: a 37 mm nozzle, about 6 m/s jet at 1300 rad/s, pump efficiency 70 %");
    end Jet37;
  end Records;

  partial model PartialJet "Water jet: T = mdot (v_jet - V), pump torque from the jet power over the pump efficiency"
    replaceable parameter Records.JetData data "Jet data" constrainedby Records.JetData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m);
    outer Simulations.Environment environment "Water density";
    Modelica.Mechanics.Rotational.Interfaces.Flange_a flange "Pump shaft";
    PlanarMechanics.Sensors.AbsoluteVelocity velocity "Velocity of the boat (inlet velocity)";
    PlanarMechanics.Sources.WorldForce thrustForce "Thrust acting on the boat";
    SI.AngularVelocity w "Pump speed";
    SI.Velocity Va "Inlet velocity (= boat speed)";
    SI.Velocity v_jet "Jet velocity";
    Real mdot(unit = "kg/s") "Mass flow";
    SI.Force T "Thrust";
    SI.Torque Q "Pump torque";
    SI.Power P_jet "Power given to the water, 1/2 mdot (v_jet^2 - Va^2)";
    SI.Power P_shaft "Power taken from the shaft";
    SI.Power P_thrust "Thrust power T Va";
  equation
    connect(velocity.frame_a, frame_a);
    connect(thrustForce.frame_b, frame_a);
    w = der(flange.phi);
    Va = velocity.v[1];
    // pump law and continuity
    v_jet = data.k_jet*w;
    mdot = environment.rho*data.A_nozzle*v_jet;
    // momentum thrust and the kinetic power put into the water
    T = mdot*(v_jet - Va);
    P_jet = 0.5*mdot*(v_jet^2 - Va^2);
    // torque: P_jet/(eta w), written without the division (regular at w = 0)
    Q = environment.rho*data.A_nozzle*data.k_jet*(v_jet^2 - Va^2)/(2*data.eta_pump);
    flange.tau = Q;
    thrustForce.force = {T, 0, 0};
    P_shaft = Q*w;
    P_thrust = T*Va;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {90, 90, 160}, lineColor = {60, 60, 60})}));
  end PartialJet;

  model Jet37WaterJet "37 mm water jet"
    extends PartialJet(redeclare replaceable Records.Jet37 data);
  end Jet37WaterJet;
end Jets;
