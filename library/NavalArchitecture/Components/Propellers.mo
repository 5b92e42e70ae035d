within NavalArchitecture.Components;
package Propellers "Propellers: the paper's kt(J), kq(J) polynomial law (constant term allowed), Wageningen B-series records"
  extends Modelica.Icons.VariantsPackage;

  package Records "Propeller data: polynomial open-water coefficients"
    extends Modelica.Icons.Package;

    partial record PropellerData "Parameters of a propeller: diameter and open-water polynomials kt(J), kq(J) up to J^4"
      extends Interfaces.ComponentData;
      parameter SI.Diameter D "Diameter";
      parameter Real kt[5](each unit = "1") "Thrust coefficient kt = kt[1] + kt[2] J + ... + kt[5] J^4";
      parameter Real kq[5](each unit = "1") "Torque coefficient kq = kq[1] + kq[2] J + ... + kq[5] J^4";
      parameter Real J_max(unit = "1") "Largest advance ratio at which kt >= 0 (end of the useful range)";
    end PropellerData;

    partial record WageningenB "Wageningen B-series propeller: kt, kq from the Oosterveld and van Oossanen (1975) polynomials"
      extends PropellerData(kt = Functions.wageningenKT(PD, AEA0, Z), kq = Functions.wageningenKQ(PD, AEA0, Z));
      parameter Real PD(unit = "1") "Pitch-diameter ratio (0.5 .. 1.4)";
      parameter Real AEA0(unit = "1") "Expanded blade area ratio (0.3 .. 1.05)";
      parameter Integer Z "Number of blades (2 .. 7)";
    end WageningenB;

    record B3_50_PD080_D65 "Wageningen B3-50, P/D 0.8, 65 mm (the boats of the paper's experiment)"
      extends WageningenB(m = 0.1, length = 0.03, width = 0.065, height = 0.065, cost = 25,
        D = 0.065, PD = 0.8, AEA0 = 0.5, Z = 3, J_max = 0.88,
        source = "B-series polynomials (Oosterveld and van Oossanen 1975) at P/D 0.8, AE/A0 0.5, Z 3; diameter chosen for the paper's speed (J about 0.6 at 3.6 m/s, near the best efficiency 0.66)");
    end B3_50_PD080_D65;

    record B3_50_PD100_D60 "Wageningen B3-50, P/D 1.0, 60 mm"
      extends WageningenB(m = 0.1, length = 0.03, width = 0.06, height = 0.06, cost = 25,
        D = 0.06, PD = 1.0, AEA0 = 0.5, Z = 3, J_max = 1.08,
        source = "B-series polynomials at P/D 1.0, AE/A0 0.5, Z 3");
    end B3_50_PD100_D60;

    record B4_55_PD090_D60 "Wageningen B4-55, P/D 0.9, 60 mm"
      extends WageningenB(m = 0.12, length = 0.03, width = 0.06, height = 0.06, cost = 30,
        D = 0.06, PD = 0.9, AEA0 = 0.55, Z = 4, J_max = 0.98,
        source = "B-series polynomials at P/D 0.9, AE/A0 0.55, Z 4");
    end B4_55_PD090_D60;
  end Records;

  partial model PartialPropeller "Propeller: thrust on the frame from kt(J), torque on the shaft from kq(J), regularised at rest"
    replaceable parameter Records.PropellerData data "Propeller data" constrainedby Records.PropellerData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m);
    outer Simulations.Environment environment "Water density";
    parameter Real n_eps(unit = "1/s") = 0.1 "Regularisation of J at rest: J = Va n/((n^2 + n_eps^2) D) (changes J by 1e-6 relative at 40 rev/s)";
    Modelica.Mechanics.Rotational.Interfaces.Flange_a flange "Propeller shaft";
    PlanarMechanics.Sensors.AbsoluteVelocity velocity "Velocity of the boat (advance velocity, no wake)";
    PlanarMechanics.Sources.WorldForce thrustForce "Thrust acting on the boat";
    Real n(unit = "1/s") "Revolutions per second";
    SI.Velocity Va "Advance velocity (= boat speed)";
    Real J(unit = "1") "Advance ratio Va/(n D), regularised";
    Real kt(unit = "1") "Thrust coefficient";
    Real kq(unit = "1") "Torque coefficient";
    SI.Force T "Thrust";
    SI.Torque Q "Torque taken from the shaft";
    Real eta0(unit = "1") "Open-water efficiency J kt/(2 pi kq) = T Va/(2 pi n Q)";
    SI.Power P_shaft "Power taken from the shaft";
    SI.Power P_thrust "Thrust power T Va";
  equation
    connect(velocity.frame_a, frame_a);
    connect(thrustForce.frame_b, frame_a);
    n = der(flange.phi)/(2*Modelica.Constants.pi);
    Va = velocity.v[1];
    // advance ratio, regular at n = 0 (where it equals 0 instead of Va/0)
    J = Va*n/((n^2 + n_eps^2)*data.D);
    kt = Functions.polynomial(data.kt, J);
    kq = Functions.polynomial(data.kq, J);
    // the paper's eq. 1 and 2: T = kt rho n^2 D^4, Q = kq rho n^2 D^5
    T = kt*environment.rho*n^2*data.D^4;
    Q = kq*environment.rho*n^2*data.D^5;
    // the shaft delivers the torque Q into the propeller
    flange.tau = Q;
    // thrust along the boat's x axis (pitch is constrained, so frame = world axes)
    thrustForce.force = {T, 0, 0};
    eta0 = J*kt/(2*Modelica.Constants.pi*max(kq, 1e-9));
    P_shaft = Q*2*Modelica.Constants.pi*n;
    P_thrust = T*Va;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {
        {Line(points = {{r[1], r[2]}, {r[1], r[2] + data.D/2*cos(flange.phi + 2*Modelica.Constants.pi*(k - 1)/data.Z)}},
          color = {200, 120, 0}, thickness = 2.5) for k in 1:data.Z},
        Ellipse(extent = {{r[1] - data.length/2, r[2] - data.D/8}, {r[1] + data.length/2, r[2] + data.D/8}}, fillColor = {110, 110, 110}, lineColor = {60, 60, 60}),
        Ellipse(extent = {{r[1] - 1.5*data.D, r[2] - 6.5*data.D}, {r[1] + 1.5*data.D, r[2] - 3.5*data.D}},
          fillColor = {255, 255, 255}, lineColor = {200, 120, 0}, alpha = 0.25 + 0.5*min(abs(n)/40, 1)),
        {Line(points = {{r[1], r[2] - 5*data.D}, {r[1] + 1.4*data.D*sin(flange.phi + 2*Modelica.Constants.pi*(k - 1)/data.Z),
          r[2] - 5*data.D + 1.4*data.D*cos(flange.phi + 2*Modelica.Constants.pi*(k - 1)/data.Z)}},
          color = {200, 120, 0}, thickness = 2.5) for k in 1:data.Z},
        Text(origin = {r[1], r[2] - 7.5*data.D}, textString = "%.0f rpm", value = 60*n, fontSize = 7)}));
  end PartialPropeller;

  model B3_50_PD080_D65Propeller "B3-50, P/D 0.8, 65 mm"
    extends PartialPropeller(redeclare replaceable Records.B3_50_PD080_D65 data);
  end B3_50_PD080_D65Propeller;

  model B3_50_PD100_D60Propeller "B3-50, P/D 1.0, 60 mm"
    extends PartialPropeller(redeclare replaceable Records.B3_50_PD100_D60 data);
  end B3_50_PD100_D60Propeller;

  model B4_55_PD090_D60Propeller "B4-55, P/D 0.9, 60 mm"
    extends PartialPropeller(redeclare replaceable Records.B4_55_PD090_D60 data);
  end B4_55_PD090_D60Propeller;
end Propellers;
