within NavalArchitecture;
package Simulations "Level 1: a concept in its environment, ready to simulate"
  extends Modelica.Icons.Package;

  model Environment "The external conditions: sun, wind, water and gravity (used as inner environment)"
    parameter SI.HeatFlux G = 610 "Solar irradiance (the paper: an average August day in Japan)";
    parameter SI.Velocity v_wind = 5 "Wind speed";
    parameter SI.Density rho = 1025 "Water density (salt water, 15 degC)";
    parameter Real nu(unit = "m2/s") = 1.188e-6 "Kinematic viscosity of the water (salt water, 15 degC)";
    parameter SI.Density rho_air = 1.225 "Air density";
    parameter SI.Acceleration g = 9.81 "Gravity";
    Modelica.Blocks.Interfaces.RealOutput irradiance(unit = "W/m2") = G "Irradiance signal";
    annotation(__pml_shape(graphics = {Water(level = 0, fillColor = {158, 202, 225}, lineColor = {49, 130, 189})}),
      defaultComponentName = "environment", defaultComponentPrefixes = "inner",
      missingInnerMessage = "No 'environment' is defined: declare 'inner NavalArchitecture.Simulations.Environment environment' in the simulation model");
  end Environment;

  partial model PartialSimulation "A boat held by a surge and a heave joint (pitch constrained) in the environment, starting at rest"
    inner Environment environment "Sun, wind, water";
    inner PlanarMechanics.PlanarWorld planarWorld(g = {0, -environment.g}) "Gravity for the bodies";
    replaceable SystemsOfInterest.Concept1 boat constrainedby SystemsOfInterest.Boat "The concept";
    PlanarMechanics.Parts.Fixed world(animate = false) "The water's frame";
    PlanarMechanics.Joints.Prismatic surge(r = {1, 0}, stateSelect = StateSelect.always, animate = false) "Surge (x): its coordinate and speed are the states";
    PlanarMechanics.Joints.Prismatic heave(r = {0, 1}, stateSelect = StateSelect.always, animate = false) "Heave (y); two prismatic joints keep the pitch at 0";
    parameter SI.Length draft_start = 0.2 "Draft at the start (released from rest)";
    output Real panel_efficiency(unit = "1") "Efficiency of one panel";
    output Real panel_area_m2(unit = "m2") "Area of one panel";
    output Real panels_area_m2(unit = "m2") "Area of all panels";
    output Real panels_mass_kg(unit = "kg") "Mass of all panels";
    output Real motor_speed_rpm(unit = "1/min") "Motor speed";
    output Real thrust_N(unit = "N") "Thrust";
    output Real draft_m(unit = "m") "Draft";
    output Real velocity_m_s(unit = "m/s") "Boat speed";
    output Real P_solar_W(unit = "W") "Power coming in (sun on the panels)";
    output Real P_electric_W(unit = "W") "Electrical power into the propulsion";
    output Real P_shaft_W(unit = "W") "Power on the thruster's shaft";
    output Real P_thrust_W(unit = "W") "Thrust power";
    output Real E_solar_J(unit = "J") "Energy come in";
    output Real E_electric_J(unit = "J") "Electrical energy into the propulsion";
    output Real E_shaft_J(unit = "J") "Energy on the thruster's shaft";
    output Real E_thrust_J(unit = "J") "Thrust work";
  initial equation
    // at rest, at the start draft
    surge.s = 0;
    surge.v = 0;
    heave.s = -draft_start;
    heave.v = 0;
    E_solar_J = 0;
    E_electric_J = 0;
    E_shaft_J = 0;
    E_thrust_J = 0;
  equation
    connect(world.frame, surge.frame_a);
    connect(surge.frame_b, heave.frame_a);
    connect(heave.frame_b, boat.frame_a);
    connect(environment.irradiance, boat.irradiance);
    panel_efficiency = boat.energy.panel_efficiency;
    panel_area_m2 = boat.energy.panel_area;
    panels_area_m2 = boat.energy.panels_area;
    panels_mass_kg = boat.energy.panels_mass;
    motor_speed_rpm = boat.propulsion.motor_speed_rpm;
    thrust_N = boat.propulsion.thrust;
    draft_m = boat.buoyancy.draft;
    velocity_m_s = surge.v;
    P_solar_W = boat.energy.P_source;
    P_electric_W = boat.propulsion.P_electric;
    P_shaft_W = boat.propulsion.P_shaft;
    P_thrust_W = boat.propulsion.P_thrust;
    // the energy audit: integrals of the power chain
    der(E_solar_J) = P_solar_W;
    der(E_electric_J) = P_electric_W;
    der(E_shaft_J) = P_shaft_W;
    der(E_thrust_J) = P_thrust_W;
    annotation(__pml_animation(followX = boat.frame_a.x, trace = {velocity_m_s}));
  end PartialSimulation;

  model Concept1 "The paper's Concept 1 in its experiment (610 W/m2, steady state by 25 s)"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.Concept1 boat);
    annotation(__pml_reference(source="Paper Table 2", velocity_m_s=3.56, draft_m=0.166,
      motor_speed_rpm=12900, thrust_N=111, panel_efficiency=0.125, panel_area_m2=0.333,
      panels_area_m2=1.99, panels_mass_kg=3.24), experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end Concept1;

  model Concept2 "The paper's Concept 2 in its experiment"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.Concept2 boat);
    annotation(__pml_reference(source="Paper Table 2", velocity_m_s=3.53, draft_m=0.185,
      motor_speed_rpm=13300, thrust_N=118, panel_efficiency=0.215, panel_area_m2=0.297,
      panels_area_m2=1.78, panels_mass_kg=5.40), experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end Concept2;

  model SolarBoat "The solar boat of the paper: Concept 1's set-up (pml simulate SolarBoat)"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.Concept1 boat);
    annotation(__pml_reference(source="Paper Table 2", velocity_m_s=3.56, draft_m=0.166,
      motor_speed_rpm=12900, thrust_N=111, panel_efficiency=0.125, panel_area_m2=0.333,
      panels_area_m2=1.99, panels_mass_kg=3.24), experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end SolarBoat;

  model Concept1MPPT "Concept 1 with an MPPT converter"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.Concept1MPPT boat);
    annotation(experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end Concept1MPPT;

  model Concept2MPPT "Concept 2 with an MPPT converter"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.Concept2MPPT boat);
    annotation(experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end Concept2MPPT;

  model WindBoat "The wind-powered concept in a 5 m/s wind"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.WindConcept boat);
    annotation(experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end WindBoat;

  model JetBoat "Concept 1 with a water jet"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.JetConcept boat);
    annotation(experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end JetBoat;

  model CatamaranBoat "Concept 1's power train on a catamaran"
    extends PartialSimulation(redeclare replaceable SystemsOfInterest.CatamaranConcept boat);
    annotation(experiment(StopTime=30, Interval=0.05, Tolerance=1e-6));
  end CatamaranBoat;
end Simulations;
