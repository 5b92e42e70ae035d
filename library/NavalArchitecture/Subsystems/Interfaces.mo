within NavalArchitecture.Subsystems;
package Interfaces "The kinds of subsystem a boat has: what each offers to the system of interest"
  extends Modelica.Icons.InterfacesPackage;

  partial model PartialEnergySource "An energy source: pins out, the irradiance input, the boat's frame"
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame";
    Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive output";
    Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative output";
    Modelica.Blocks.Interfaces.RealInput irradiance(unit = "W/m2") "Solar irradiance";
    SI.Power P_source "Power coming in from the environment (sunlight on the panels, wind through the rotor)";
    SI.Power P_out "Electrical power delivered at the pins";
    parameter SI.Efficiency panel_efficiency = 0 "Efficiency of one panel at STC (0 without panels)";
    parameter SI.Area panel_area = 0 "Area of one panel (0 without panels)";
    parameter SI.Area panels_area = 0 "Area of all panels";
    parameter SI.Mass panels_mass = 0 "Mass of all panels";
  equation
    P_out = -(p.v - n.v)*p.i;
  end PartialEnergySource;

  partial model PartialPropulsion "Electrical power in at the pins, thrust out on the frame"
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame";
    Modelica.Electrical.Analog.Interfaces.PositivePin p "Positive input";
    Modelica.Electrical.Analog.Interfaces.NegativePin n "Negative input";
    Real motor_speed_rpm(unit = "1/min") "Motor speed";
    SI.Force thrust "Thrust";
    SI.Power P_electric "Electrical power taken in";
    SI.Power P_shaft "Power delivered to the thruster's shaft";
    SI.Power P_thrust "Thrust power (thrust times boat speed)";
  equation
    P_electric = (p.v - n.v)*p.i;
  end PartialPropulsion;

  partial model PartialBuoyancy "Hulls on the frame: buoyancy and resistance"
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame (its origin at the keel)";
    SI.Length draft "Draft";
    SI.Force resistance "Total resistance";
  end PartialBuoyancy;

  partial model PartialOverheadStructure "Masses that are not modelled otherwise"
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame";
  end PartialOverheadStructure;
end Interfaces;
