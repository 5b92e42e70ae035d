within NavalArchitecture.Components;
package Hulls "Hulls: the paper's half-ellipsoid hull (ITTC-57 friction, Thomsen wetted surface) with buoyancy from the immersed cap"
  extends Modelica.Icons.VariantsPackage;

  package Records "Hull data"
    extends Modelica.Icons.Package;

    partial record HullData "Parameters of an ellipsoid hull"
      extends Interfaces.ComponentData;
      parameter SI.Length a "Semi-axis along x (half the length; Lwl = 2a)";
      parameter SI.Length b "Semi-axis along the beam (half the width)";
      parameter SI.Length c "Vertical semi-axis (half the height)";
      parameter Real p_thomsen(unit = "1") = 1.6 "Exponent of Thomsen's surface formula (the paper's eq. 8)";
      parameter SI.TranslationalDampingConstant d_heave "Linear heave damping (stands in for the radiation damping the model leaves out)";
      parameter Real Re_min(unit = "1") = 1e4 "Regularisation of the ITTC line at rest (Re is replaced by sqrt(Re^2 + Re_min^2))";
      parameter SI.Velocity V_eps = 1e-3 "Regularisation of |V| in the drag law";
    end HullData;

    record Ellipsoid2m "2 m ellipsoid hull, 0.24 m beam, 0.4 m height, 22 kg"
      extends HullData(m = 22, length = 2, width = 0.24, height = 0.4, cost = 400,
        a = 1.0, b = 0.12, c = 0.2, d_heave = 400,
        source = "Chosen: a slender 2 m glass-fibre hull that carries the 2 m2 panel deck at a draft near the paper's 0.166 m; d_heave gives a heave damping ratio of about 0.5 for the 40 kg boat");
    end Ellipsoid2m;

    record Catamaran2m "One float of a 2 m catamaran: 0.16 m beam, 0.3 m height, 9 kg"
      extends HullData(m = 9, length = 2, width = 0.16, height = 0.3, cost = 250,
        a = 1.0, b = 0.08, c = 0.15, d_heave = 200,
        source = "Chosen: one of two floats of a catamaran of about the same displacement");
    end Catamaran2m;
  end Records;

  partial model PartialHull "Hull: buoyancy of the immersed ellipsoid cap, ITTC-57 friction drag, heave damping; the frame origin is the keel"
    replaceable parameter Records.HullData data "Hull data" constrainedby Records.HullData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m, r = {0, data.c});
    outer Simulations.Environment environment "Water density and viscosity, gravity";
    final parameter SI.Area S = 0.5*Functions.thomsenEllipsoidArea(data.a, data.b, data.c, data.p_thomsen)
      "Wetted surface: the lower half of the ellipsoid (the paper's eq. 8), constant";
    final parameter SI.Length Lwl = 2*data.a "Waterline length";
    PlanarMechanics.Sensors.AbsoluteVelocity velocity "Velocity of the hull";
    PlanarMechanics.Sources.WorldForce waterForce "Buoyancy, friction and heave damping acting on the hull";
    SI.Length draft "Depth of the keel below the waterline (y = 0)";
    SI.Volume displacement "Immersed volume";
    SI.Velocity V "Surge velocity";
    SI.Velocity V_heave "Heave velocity";
    Real Re(unit = "1") "Reynolds number";
    Real Cf(unit = "1") "Friction coefficient (ITTC-57)";
    SI.Force R "Friction resistance";
    SI.Force F_buoyancy "Buoyancy";
    SI.Force F_damping "Heave damping force";
    SI.Power P_drag "Power dissipated by the resistance";
  equation
    connect(velocity.frame_a, frame_a);
    connect(waterForce.frame_b, frame_a);
    draft = -frame_a.y;
    V = velocity.v[1];
    V_heave = velocity.v[2];
    // buoyancy: rho g times the immersed volume of the ellipsoid below the waterline
    displacement = Functions.ellipsoidCapVolume(data.a, data.b, data.c, draft);
    F_buoyancy = environment.rho*environment.g*displacement;
    // friction resistance: R = 1/2 Cf rho S V^2 against the motion (|V| regularised at rest)
    Re = sqrt(V^2 + data.V_eps^2)*Lwl/environment.nu;
    Cf = Functions.ittc57(Re, data.Re_min);
    R = 0.5*Cf*environment.rho*S*V*sqrt(V^2 + data.V_eps^2);
    // linear heave damping
    F_damping = -data.d_heave*V_heave;
    waterForce.force = {-R, F_buoyancy + F_damping, 0};
    P_drag = R*V;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Ellipse(extent = {{-data.a, 0}, {data.a, 2*data.c}}, fillColor = {235, 235, 225}, lineColor = {80, 80, 80}, thickness = 1.5)}));
  end PartialHull;

  model Ellipsoid2mHull "The paper's mono-hull"
    extends PartialHull(redeclare replaceable Records.Ellipsoid2m data);
  end Ellipsoid2mHull;

  model Catamaran2mFloat "One float of a catamaran"
    extends PartialHull(redeclare replaceable Records.Catamaran2m data);
  end Catamaran2mFloat;
end Hulls;
