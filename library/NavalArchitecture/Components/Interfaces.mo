within NavalArchitecture.Components;
package Interfaces "What every component shares: the data every record has, and a body on the boat's frame"
  extends Modelica.Icons.InterfacesPackage;

  partial record ComponentData "Data every component record has: size, mass and cost"
    parameter SI.Mass m "Mass";
    parameter SI.Length length "Overall length (along x, surge)";
    parameter SI.Length width "Overall width";
    parameter SI.Length height "Overall height";
    parameter Real cost(unit="EUR") "Purchase cost";
    parameter String source "Where the values come from";
  end ComponentData;

  partial model PartialMassOnFrame "A component with mass: its own rigid body, mounted on the boat's shared frame at r"
    parameter SI.Position r[2] = {0, 0} "Position of the component's centre of mass relative to the boat frame (x forward, y up)";
    parameter SI.Mass m_body "Mass of the component's body";
    parameter SI.Inertia I_body = 1e-3 "Moment of inertia of the body about its centre of mass (z axis)";
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame";
    PlanarMechanics.Parts.FixedTranslation mount(r = r) "Rigid mounting from the boat frame to the centre of mass";
    PlanarMechanics.Parts.Body body(m = m_body, I = I_body) "The component's mass (its weight acts through the world's gravity)";
  equation
    // rigid attachment: the body moves with the boat frame (a position constraint that
    // index reduction resolves)
    connect(frame_a, mount.frame_a);
    connect(mount.frame_b, body.frame_a);
  end PartialMassOnFrame;
end Interfaces;
