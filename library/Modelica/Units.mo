within Modelica;
package Units "Unit types (SI and non-SI) and unit conversion functions"
  extends Modelica.Icons.Package;

  package SI "Real types with SI units (ISO 80000), as used by the library"
    extends Modelica.Icons.Package;

    // Space and time
    type Angle = Real(final quantity="Angle", final unit="rad", displayUnit="deg");
    type Length = Real(final quantity="Length", final unit="m");
    type Position = Length;
    type Distance = Length(min=0);
    type Height = Length(min=0);
    type Radius = Length(min=0);
    type Diameter = Length(min=0);
    type Area = Real(final quantity="Area", final unit="m2");
    type Volume = Real(final quantity="Volume", final unit="m3");
    type Time = Real(final quantity="Time", final unit="s");
    type AngularVelocity = Real(final quantity="AngularVelocity", final unit="rad/s");
    type AngularAcceleration = Real(final quantity="AngularAcceleration", final unit="rad/s2");
    type Velocity = Real(final quantity="Velocity", final unit="m/s");
    type Acceleration = Real(final quantity="Acceleration", final unit="m/s2");
    type Period = Real(final quantity="Time", final unit="s");
    type Frequency = Real(final quantity="Frequency", final unit="Hz");
    type AngularFrequency = Real(final quantity="AngularFrequency", final unit="rad/s");
    type DampingCoefficient = Real(final quantity="DampingCoefficient", final unit="s-1");
    type Damping = DampingCoefficient;

    // Mechanics
    type Mass = Real(quantity="Mass", final unit="kg", min=0);
    type Density = Real(final quantity="Density", final unit="kg/m3", displayUnit="g/cm3", min=0.0);
    type MomentOfInertia = Real(final quantity="MomentOfInertia", final unit="kg.m2");
    type Inertia = MomentOfInertia;
    type Momentum = Real(final quantity="Momentum", final unit="kg.m/s");
    type AngularMomentum = Real(final quantity="AngularMomentum", final unit="kg.m2/s");
    type Force = Real(final quantity="Force", final unit="N");
    type Weight = Force;
    type Torque = Real(final quantity="Torque", final unit="N.m");
    type MomentOfForce = Torque;
    type Pressure = Real(final quantity="Pressure", final unit="Pa", displayUnit="bar");
    type AbsolutePressure = Pressure(min=0.0, nominal=1e5);
    type Energy = Real(final quantity="Energy", final unit="J");
    type Work = Real(final quantity="Work", final unit="J");
    type Power = Real(final quantity="Power", final unit="W");
    type TranslationalSpringConstant = Real(final quantity="TranslationalSpringConstant", final unit="N/m");
    type TranslationalDampingConstant = Real(final quantity="TranslationalDampingConstant", final unit="N.s/m");
    type RotationalSpringConstant = Real(final quantity="RotationalSpringConstant", final unit="N.m/rad");
    type RotationalDampingConstant = Real(final quantity="RotationalDampingConstant", final unit="N.m.s/rad");

    // Heat
    type ThermodynamicTemperature = Real(
        final quantity="ThermodynamicTemperature",
        final unit="K",
        min=0.0,
        start=288.15,
        nominal=300,
        displayUnit="degC") "Absolute temperature" annotation(absoluteValue=true);
    type Temperature = ThermodynamicTemperature;
    type TemperatureDifference = Real(final quantity="ThermodynamicTemperature", final unit="K")
      annotation(absoluteValue=false);
    type TemperatureSlope = Real(final quantity="TemperatureSlope", final unit="K/s");
    type LinearTemperatureCoefficient = Real(final quantity="LinearTemperatureCoefficient", final unit="1/K");
    type HeatFlowRate = Real(final quantity="Power", final unit="W");
    type HeatFlux = Real(final quantity="HeatFlux", final unit="W/m2");
    type HeatCapacity = Real(final quantity="HeatCapacity", final unit="J/K");
    type SpecificHeatCapacity = Real(final quantity="SpecificHeatCapacity", final unit="J/(kg.K)");
    type ThermalConductance = Real(final quantity="ThermalConductance", final unit="W/K");
    type ThermalResistance = Real(final quantity="ThermalResistance", final unit="K/W");
    type ThermalConductivity = Real(final quantity="ThermalConductivity", final unit="W/(m.K)");
    type CoefficientOfHeatTransfer = Real(final quantity="CoefficientOfHeatTransfer", final unit="W/(m2.K)");

    // Electricity
    type ElectricCurrent = Real(final quantity="ElectricCurrent", final unit="A");
    type Current = ElectricCurrent;
    type ElectricCharge = Real(final quantity="ElectricCharge", final unit="C");
    type Charge = ElectricCharge;
    type ElectricPotential = Real(final quantity="ElectricPotential", final unit="V");
    type Voltage = ElectricPotential;
    type Capacitance = Real(final quantity="Capacitance", final unit="F", min=0);
    type Inductance = Real(final quantity="Inductance", final unit="H");
    type Resistance = Real(final quantity="Resistance", final unit="Ohm");
    type Conductance = Real(final quantity="Conductance", final unit="S");
    type FaradayConstant = Real(final quantity="FaradayConstant", final unit="C/mol");
    type MagneticFluxDensity = Real(final quantity="MagneticFluxDensity", final unit="T");
    type Permeability = Real(final quantity="Permeability", final unit="V.s/(A.m)");
    type Permittivity = Real(final quantity="Permittivity", final unit="F/m", min=0);

    // Amount of substance and physical constants
    type AmountOfSubstance = Real(final quantity="AmountOfSubstance", final unit="mol", min=0);
    type MolarMass = Real(final quantity="MolarMass", final unit="kg/mol", min=0);
    type PerUnit = Real(unit="1");
    type DimensionlessRatio = Real(final unit="1");
    type Efficiency = Real(final quantity="Efficiency", final unit="1", min=0);

    // --- added for Modelica.Electrical.Analog (kept together for merging) ---
    type MagneticFlux = Real(final quantity="MagneticFlux", final unit="Wb");
    type ElectricalTorqueConstant = Real(final quantity="ElectricalTorqueConstant", final unit="N.m/A");
    type ElectricalForceConstant = Real(final quantity="ElectricalForceConstant", final unit="N/A");
    // --- end of the Electrical.Analog additions ---

    annotation(Documentation(info="<html><p>Type definitions with quantity and unit attributes
following ISO 80000. Unit strings use the Modelica unit syntax (\".\" for products, digits for
exponents).</p></html>"));
  end SI;

  package NonSI "Real types with common non-SI units"
    extends Modelica.Icons.Package;

    type Temperature_degC = Real(final quantity="ThermodynamicTemperature", final unit="degC")
      "Absolute temperature in degree Celsius" annotation(absoluteValue=true);
    type Temperature_degF = Real(final quantity="ThermodynamicTemperature", final unit="degF")
      "Absolute temperature in degree Fahrenheit" annotation(absoluteValue=true);
    type Angle_deg = Real(final quantity="Angle", final unit="deg") "Angle in degree";
    type AngularVelocity_rpm = Real(final quantity="AngularVelocity", final unit="1/min")
      "Angular velocity in revolutions per minute";
    type Velocity_kmh = Real(final quantity="Velocity", final unit="km/h") "Velocity in kilometres per hour";
    type Time_hour = Real(final quantity="Time", final unit="h") "Time in hours";
    type Pressure_bar = Real(final quantity="Pressure", final unit="bar") "Pressure in bar";
  end NonSI;

  package Conversions "Functions converting between SI and non-SI units"
    extends Modelica.Icons.Package;

    function to_degC "Kelvin -> degree Celsius"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.Temperature Kelvin "Temperature in K";
      output Modelica.Units.NonSI.Temperature_degC Celsius "Temperature in degC";
    algorithm
      Celsius := Kelvin + Modelica.Constants.T_zero;
      annotation(Inline=true);
    end to_degC;

    function from_degC "Degree Celsius -> Kelvin"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.Temperature_degC Celsius "Temperature in degC";
      output Modelica.Units.SI.Temperature Kelvin "Temperature in K";
    algorithm
      Kelvin := Celsius - Modelica.Constants.T_zero;
      annotation(Inline=true);
    end from_degC;

    function to_deg "Radian -> degree"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.Angle radian "Angle in rad";
      output Modelica.Units.NonSI.Angle_deg degree "Angle in deg";
    algorithm
      degree := (180.0/Modelica.Constants.pi)*radian;
      annotation(Inline=true);
    end to_deg;

    function from_deg "Degree -> radian"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.Angle_deg degree "Angle in deg";
      output Modelica.Units.SI.Angle radian "Angle in rad";
    algorithm
      radian := (Modelica.Constants.pi/180.0)*degree;
      annotation(Inline=true);
    end from_deg;

    function to_rpm "Radian per second -> revolutions per minute"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.AngularVelocity rs "Angular velocity in rad/s";
      output Modelica.Units.NonSI.AngularVelocity_rpm rpm "Angular velocity in 1/min";
    algorithm
      rpm := (30/Modelica.Constants.pi)*rs;
      annotation(Inline=true);
    end to_rpm;

    function from_rpm "Revolutions per minute -> radian per second"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.AngularVelocity_rpm rpm "Angular velocity in 1/min";
      output Modelica.Units.SI.AngularVelocity rs "Angular velocity in rad/s";
    algorithm
      rs := (Modelica.Constants.pi/30)*rpm;
      annotation(Inline=true);
    end from_rpm;

    function to_kmh "Metre per second -> kilometre per hour"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.Velocity ms "Velocity in m/s";
      output Modelica.Units.NonSI.Velocity_kmh kmh "Velocity in km/h";
    algorithm
      kmh := 3.6*ms;
      annotation(Inline=true);
    end to_kmh;

    function from_kmh "Kilometre per hour -> metre per second"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.Velocity_kmh kmh "Velocity in km/h";
      output Modelica.Units.SI.Velocity ms "Velocity in m/s";
    algorithm
      ms := kmh/3.6;
      annotation(Inline=true);
    end from_kmh;

    function to_hour "Second -> hour"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.Time s "Time in s";
      output Modelica.Units.NonSI.Time_hour hour "Time in h";
    algorithm
      hour := s/3600;
      annotation(Inline=true);
    end to_hour;

    function from_hour "Hour -> second"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.Time_hour hour "Time in h";
      output Modelica.Units.SI.Time s "Time in s";
    algorithm
      s := 3600*hour;
      annotation(Inline=true);
    end from_hour;

    function to_bar "Pascal -> bar"
      extends Modelica.Icons.Function;
      input Modelica.Units.SI.Pressure Pa "Pressure in Pa";
      output Modelica.Units.NonSI.Pressure_bar bar "Pressure in bar";
    algorithm
      bar := Pa/1e5;
      annotation(Inline=true);
    end to_bar;

    function from_bar "Bar -> pascal"
      extends Modelica.Icons.Function;
      input Modelica.Units.NonSI.Pressure_bar bar "Pressure in bar";
      output Modelica.Units.SI.Pressure Pa "Pressure in Pa";
    algorithm
      Pa := 1e5*bar;
      annotation(Inline=true);
    end from_bar;
  end Conversions;

  annotation(Documentation(info="<html><p>Unit types: <code>SI</code> for SI units,
<code>NonSI</code> for a few common other units, and <code>Conversions</code> between them.</p></html>"));
end Units;
