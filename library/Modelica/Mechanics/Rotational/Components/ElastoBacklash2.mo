within Modelica.Mechanics.Rotational.Components;
model ElastoBacklash2
  "Backlash in series with a linear spring and damper; the contact torque does not pull but may jump at contact"
  parameter SI.RotationalSpringConstant c(final min=Modelica.Constants.small, start=1.0e5)
    "Spring constant of the contact (c > 0 required)";
  parameter SI.RotationalDampingConstant d(final min=0, start=0) "Damping constant of the contact";
  parameter SI.Angle b(final min=0) = 0 "Total backlash";
  parameter SI.Angle phi_rel0 = 0 "Relative angle at the middle of the backlash";
  extends Modelica.Mechanics.Rotational.Interfaces.PartialCompliantWithRelativeStates;
  extends Modelica.Thermal.HeatTransfer.Interfaces.PartialElementaryConditionalHeatPortWithoutT;
protected
  final parameter SI.Angle bMax = b/2 "Upper end of the backlash band of phi_rel - phi_rel0";
  final parameter SI.Angle bMin = -bMax "Lower end of the backlash band of phi_rel - phi_rel0";
  // below this backlash the element is a plain spring-damper (no endless chattering at b = 0)
  constant SI.Angle bEps = 1e-10 "Smallest backlash taken into account";
  SI.Angle phi_diff = phi_rel - phi_rel0 "Relative angle from the middle of the backlash";
  SI.Torque tau_c "Spring torque of the contact";
  SI.Torque tau_d "Damper torque of the contact";
equation
  // spring: compressed by the penetration beyond the band (at initialization a line of slope
  // c/3 over 1.5*[bMin, bMax], as in ElastoBacklash)
  tau_c = if initial() and abs(phi_diff) <= 1.5*bMax then c/3*phi_diff
          else if phi_diff > bMax then c*(phi_diff - bMax)
          else if phi_diff < bMin then c*(phi_diff - bMin) else 0;
  tau_d = d*w_rel;
  // contact torque: spring plus damper, set to zero where it would pull; contact and release
  // are events (the torque jumps by the damper torque when contact starts)
  tau = if b <= bEps or initial() then tau_c + tau_d
        else if phi_diff > bMax then max(tau_c + tau_d, 0)
        else if phi_diff < bMin then min(tau_c + tau_d, 0)
        else 0;
  // the part of the transmitted torque that is not the spring's is dissipated
  lossPower = (tau - tau_c)*w_rel;
end ElastoBacklash2;
