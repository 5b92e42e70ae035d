within NavalArchitecture.Components;
package Windmills "Wind turbines with a DC generator (the paper's alternative energy source)"
  extends Modelica.Icons.VariantsPackage;

  package Records "Wind-turbine data"
    extends Modelica.Icons.Package;

    partial record WindmillData "Parameters of a small wind turbine with a DC PM generator"
      extends Interfaces.ComponentData;
      parameter SI.Radius R_rotor "Rotor radius";
      parameter Real Cp_max(unit = "1") "Largest power coefficient (below the Betz limit 16/27)";
      parameter Real lambda_opt(unit = "1") "Tip-speed ratio of Cp_max";
      parameter SI.Inertia J_rotor "Rotor inertia";
      parameter SI.ElectricalTorqueConstant k_gen "Generator constant";
      parameter SI.Resistance R_gen "Generator winding resistance";
    end WindmillData;

    record Rotor80cm "0.8 m diameter three-blade turbine"
      extends WindmillData(m = 4, length = 0.3, width = 0.8, height = 1.2, cost = 300,
        R_rotor = 0.4, Cp_max = 0.4, lambda_opt = 6, J_rotor = 0.05, k_gen = 0.15, R_gen = 0.5,
        source = "Chosen like a small marine wind charger; Cp(lambda) parabola through (0, 0) and (lambda_opt, Cp_max)");
    end Rotor80cm;
  end Records;

  partial model PartialWindmill "Wind turbine: P = 1/2 rho_air A Cp(lambda) v^3 on an inertia, driving a DC generator"
    replaceable parameter Records.WindmillData data "Turbine data" constrainedby Records.WindmillData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m, r = {0, 0.8});
    outer Simulations.Environment environment "Wind speed and air density";
    Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive terminal";
    Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative terminal";
    Modelica.Mechanics.Rotational.Components.Inertia rotor(J = data.J_rotor) "Rotor";
    Modelica.Mechanics.Rotational.Sources.Torque aero "Aerodynamic torque on the rotor";
    Modelica.Electrical.Analog.Basic.RotationalEMF generator(k = data.k_gen) "Generator";
    Modelica.Electrical.Analog.Basic.Resistor winding(R = data.R_gen) "Winding resistance";
    SI.Velocity v_wind "Apparent wind speed at the rotor";
    Real lambda(unit = "1") "Tip-speed ratio w R/v";
    Real Cp(unit = "1") "Power coefficient";
    SI.Power P_wind "Power of the wind through the rotor disc";
    SI.Power P_rotor "Aerodynamic power taken by the rotor";
  initial equation
    // the rotor starts at rest
    rotor.phi = 0;
    rotor.w = 0;
  equation
    connect(aero.flange, rotor.flange_a);
    connect(rotor.flange_b, generator.flange);
    connect(generator.p, winding.n);
    connect(winding.p, p);
    connect(generator.n, n);
    v_wind = environment.v_wind;
    lambda = rotor.w*data.R_rotor/max(v_wind, 0.1);
    // Cp(lambda) = Cp_max (lambda/lambda_opt)(2 - lambda/lambda_opt)
    Cp = data.Cp_max*(lambda/data.lambda_opt)*(2 - lambda/data.lambda_opt);
    P_wind = 0.5*environment.rho_air*Modelica.Constants.pi*data.R_rotor^2*v_wind^3;
    // aerodynamic torque Cp P_wind/w, written without the division: regular at w = 0 and v = 0
    aero.tau = 0.5*environment.rho_air*Modelica.Constants.pi*data.R_rotor^3*data.Cp_max/data.lambda_opt*v_wind*(2*v_wind - rotor.w*data.R_rotor/data.lambda_opt);
    P_rotor = aero.tau*rotor.w;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Line(points = {{r[1], 0.45}, {r[1], r[2]}}, color = {90, 90, 90}, thickness = 2),
        {Line(points = {{r[1], r[2]}, {r[1], r[2] + data.R_rotor*cos(rotor.phi + 2*Modelica.Constants.pi*(k - 1)/3)}},
          color = {70, 70, 70}, thickness = 3) for k in 1:3},
        Ellipse(extent = {{r[1] - 0.04, r[2] - 0.04}, {r[1] + 0.04, r[2] + 0.04}}, fillColor = {90, 90, 90})}));
  end PartialWindmill;

  model Rotor80cmWindmill "0.8 m wind turbine"
    extends PartialWindmill(redeclare replaceable Records.Rotor80cm data);
  end Rotor80cmWindmill;

  annotation(Documentation(info="<html><p>The rotor's aerodynamic force on the boat is left out
(the wind is taken as a beam wind); only its power reaches the generator.</p></html>"));
end Windmills;
