within Modelica.Mechanics.Rotational.Components;
model Inertia "Rigid rotating body with moment of inertia J"
  Modelica.Mechanics.Rotational.Interfaces.Flange_a flange_a "Driving flange";
  Modelica.Mechanics.Rotational.Interfaces.Flange_b flange_b "Driven flange";
  parameter SI.Inertia J(min=0, start=1) "Moment of inertia about the axis";
  parameter StateSelect stateSelect = StateSelect.default "Priority to use phi and w as states"
    annotation(HideResult=true);
  SI.Angle phi(stateSelect=stateSelect) "Absolute rotation angle of the body";
  SI.AngularVelocity w(stateSelect=stateSelect) "Absolute angular velocity (= der(phi))";
  SI.AngularAcceleration a "Absolute angular acceleration (= der(w))";
equation
  phi = flange_a.phi;
  phi = flange_b.phi;
  w = der(phi);
  a = der(w);
  // Euler's equation about a fixed axis: the two cut torques accelerate the body
  J*a = flange_a.tau + flange_b.tau;
end Inertia;
