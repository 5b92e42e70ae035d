within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialCompliant "Massless element transmitting a torque tau between two flanges"
  extends PartialTwoFlanges;
  SI.Angle phi_rel(start=0) "Relative rotation angle (= flange_b.phi - flange_a.phi)";
  SI.Torque tau "Torque transmitted by the element (= flange_b.tau)";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  flange_b.tau = tau;
  flange_a.tau = -tau;
end PartialCompliant;
