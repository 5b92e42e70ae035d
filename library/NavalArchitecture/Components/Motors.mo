within NavalArchitecture.Components;
package Motors "DC permanent-magnet motors assembled from Modelica.Electrical.Analog and Modelica.Mechanics.Rotational parts"
  extends Modelica.Icons.VariantsPackage;

  package Records "Motor data"
    extends Modelica.Icons.Package;

    partial record MotorData "Parameters of a DC permanent-magnet motor"
      extends Interfaces.ComponentData;
      parameter SI.Resistance R "Armature resistance";
      parameter SI.Inductance L "Armature inductance";
      parameter SI.ElectricalTorqueConstant k "Torque constant (= back-EMF constant, V.s/rad)";
      parameter SI.Inertia J_rotor "Rotor inertia";
      parameter SI.RotationalDampingConstant d "Viscous friction of bearings and brushes";
      parameter SI.Voltage V_nominal "Nominal voltage (documentation)";
    end MotorData;

    record Speed700 "700-size brushed DC motor, about 735 rpm/V, 12-24 V, 150 W class"
      extends MotorData(m = 0.6, length = 0.1, width = 0.05, height = 0.05, cost = 45,
        R = 0.30, L = 1e-4, k = 0.013, J_rotor = 2e-5, d = 2.7e-6, V_nominal = 18,
        source = "Chosen like a hobby 700-size motor datasheet: Kv = 1/k = 76.9 rad/s/V (735 rpm/V), no-load speed at 18 V about 13200 rpm, stall current 60 A at 18 V; friction d gives about 5 W at 13000 rpm");
    end Speed700;

    record Speed600 "600-size brushed DC motor, about 900 rpm/V, lighter and less efficient"
      extends MotorData(m = 0.35, length = 0.08, width = 0.04, height = 0.04, cost = 25,
        R = 0.45, L = 8e-5, k = 0.0106, J_rotor = 1e-5, d = 2.0e-6, V_nominal = 12,
        source = "Chosen like a hobby 600-size motor datasheet: Kv = 94 rad/s/V (900 rpm/V)");
    end Speed600;
  end Records;

  partial model PartialMotor "DC PM motor: resistance, inductance and EMF converter in series, rotor inertia and friction, body on the frame"
    replaceable parameter Records.MotorData data "Motor data" constrainedby Records.MotorData;
    extends Interfaces.PartialMassOnFrame(m_body = data.m);
    Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive terminal";
    Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative terminal";
    Modelica.Mechanics.Rotational.Interfaces.Flange_b flange "Output shaft";
    Modelica.Electrical.Analog.Basic.Resistor resistor(R = data.R) "Armature resistance (copper losses)";
    Modelica.Electrical.Analog.Basic.Inductor inductor(L = data.L) "Armature inductance";
    Modelica.Electrical.Analog.Basic.RotationalEMF emf(k = data.k) "Conversion of current to torque and speed to back-EMF";
    Modelica.Mechanics.Rotational.Components.Inertia rotor(J = data.J_rotor, stateSelect = StateSelect.prefer) "Rotor (its angle and speed preferred as states)";
    Modelica.Mechanics.Rotational.Components.Damper friction(d = data.d) "Viscous friction to the housing";
    Modelica.Mechanics.Rotational.Components.Fixed housing "Housing (shaft torques act about x, outside the plane)";
    SI.AngularVelocity w "Shaft speed";
    Real speed_rpm(unit = "1/min") "Shaft speed in revolutions per minute";
    SI.Voltage v "Terminal voltage";
    SI.Current i "Current into p";
    SI.Power P_el "Electrical power taken in (v i)";
    SI.Power P_shaft "Mechanical power delivered at the shaft";
  initial equation
    // the motor starts at rest and without current
    rotor.phi = 0;
    rotor.w = 0;
    inductor.i = 0;
  equation
    connect(p, resistor.p);
    connect(resistor.n, inductor.p);
    connect(inductor.n, emf.p);
    connect(emf.n, n);
    connect(emf.flange, rotor.flange_a);
    connect(rotor.flange_b, flange);
    connect(friction.flange_a, housing.flange);
    connect(friction.flange_b, rotor.flange_a);
    w = rotor.w;
    speed_rpm = w*60/(2*Modelica.Constants.pi);
    v = p.v - n.v;
    i = p.i;
    P_el = v*i;
    // the flange's cut torque is what the load takes: power out = -flange.tau * w
    P_shaft = -flange.tau*w;
    annotation(__pml_shape(x = frame_a.x, y = frame_a.y, phi = frame_a.phi,
      graphics = {Rectangle(extent = {{r[1] - data.length/2, r[2] - data.height/2}, {r[1] + data.length/2, r[2] + data.height/2}},
        fillColor = {150, 30, 30}, lineColor = {60, 60, 60})}));
  end PartialMotor;

  model Speed700Motor "700-size DC motor"
    extends PartialMotor(redeclare replaceable Records.Speed700 data);
  end Speed700Motor;

  model Speed600Motor "600-size DC motor"
    extends PartialMotor(redeclare replaceable Records.Speed600 data);
  end Speed600Motor;
end Motors;
