within NavalArchitecture.Components;
package Gearboxes "Gearboxes: a fixed ratio with a constant efficiency, plus mass and cost"
  extends Modelica.Icons.VariantsPackage;

  package Records "Gearbox data"
    extends Modelica.Icons.Package;

    partial record GearboxData "Parameters of a gearbox"
      extends Interfaces.ComponentData;
      parameter Real ratio(unit = "1") "Transmission ratio w_in/w_out";
      parameter SI.Efficiency eta "Efficiency for power flowing from flange_a to flange_b";
    end GearboxData;

    record Planetary235 "Single-stage planetary gearbox, ratio 2.35, 97 %"
      extends GearboxData(m = 0.25, length = 0.05, width = 0.04, height = 0.04, cost = 35,
        ratio = 2.35, eta = 0.97,
        source = "Chosen: a single-stage planetary stage, 97 % (typical per stage)");
    end Planetary235;

    record Spur3 "Spur gear pair, ratio 3, 95 %"
      extends GearboxData(m = 0.3, length = 0.06, width = 0.05, height = 0.03, cost = 20,
        ratio = 3, eta = 0.95, source = "Chosen: one spur pair, 95 %");
    end Spur3;

    record Direct "Direct drive (no gearbox)"
      extends GearboxData(m = 0.02, length = 0.02, width = 0.01, height = 0.01, cost = 2,
        ratio = 1, eta = 1, source = "A shaft coupling");
    end Direct;
  end Records;

  partial model PartialGearbox "Gearbox: ideal gear kinematics (as Rotational.IdealGear) with a constant efficiency, body on the frame"
    replaceable parameter Records.GearboxData data "Gearbox data" constrainedby Records.GearboxData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m);
    Modelica.Mechanics.Rotational.Interfaces.Flange_a flange_a "Input shaft (motor side)";
    Modelica.Mechanics.Rotational.Interfaces.Flange_b flange_b "Output shaft (propeller side)";
    SI.Power P_loss "Power lost in the gear";
  equation
    // kinematics of an ideal gear with a fixed housing: phi_a = ratio phi_b
    flange_a.phi = data.ratio*flange_b.phi;
    // torque: the output torque is the ideal one times the efficiency (power flowing a -> b)
    flange_b.tau = -data.eta*data.ratio*flange_a.tau;
    P_loss = flange_a.tau*der(flange_a.phi) + flange_b.tau*der(flange_b.phi);
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {120, 120, 120}, lineColor = {60, 60, 60})}));
  end PartialGearbox;

  model Planetary235Gearbox "Planetary gearbox, ratio 2.35"
    extends PartialGearbox(redeclare replaceable Records.Planetary235 data);
  end Planetary235Gearbox;

  model Spur3Gearbox "Spur gearbox, ratio 3"
    extends PartialGearbox(redeclare replaceable Records.Spur3 data);
  end Spur3Gearbox;

  model DirectDrive "No reduction"
    extends PartialGearbox(redeclare replaceable Records.Direct data);
  end DirectDrive;
end Gearboxes;
