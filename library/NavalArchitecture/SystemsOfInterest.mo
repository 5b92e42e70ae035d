within NavalArchitecture;
package SystemsOfInterest "Level 2: boats assembled from subsystems; a concept is a set of subsystem redeclarations"
  extends Modelica.Icons.Package;

  partial model Boat "A boat: energy source, propulsion, buoyancy and overhead on one shared frame, wired by pins"
    replaceable Subsystems.SolarToElectricalConcept1 energy constrainedby Subsystems.Interfaces.PartialEnergySource "Energy source";
    replaceable Subsystems.ElectricalToThrustPropeller propulsion constrainedby Subsystems.Interfaces.PartialPropulsion "Propulsion";
    replaceable Subsystems.SingleHull buoyancy constrainedby Subsystems.Interfaces.PartialBuoyancy "Hulls";
    replaceable Subsystems.DeckOverhead overhead constrainedby Subsystems.Interfaces.PartialOverheadStructure "Overhead";
    PlanarMechanics.Interfaces.Frame_a frame_a "The boat's shared frame (origin at the keel, x forward, y up)";
    Modelica.Blocks.Interfaces.RealInput irradiance(unit = "W/m2") "Solar irradiance";
    Modelica.Electrical.Analog.Basic.Ground ground "Reference potential (the motor's negative terminal)";
  equation
    // electrical: the source feeds the propulsion
    connect(energy.p, propulsion.p);
    connect(energy.n, propulsion.n);
    connect(propulsion.n, ground.p);
    // mechanical: every subsystem acts on the same frame
    connect(energy.frame_a, frame_a);
    connect(propulsion.frame_a, frame_a);
    connect(buoyancy.frame_a, frame_a);
    connect(overhead.frame_a, frame_a);
    connect(irradiance, energy.irradiance);
  end Boat;

  model Concept1 "The paper's Concept 1: six mid-range panels (12.5 %) wired to the motor"
    extends Boat(redeclare replaceable Subsystems.SolarToElectricalConcept1 energy);
  end Concept1;

  model Concept2 "The paper's Concept 2: six high-efficiency panels (21.5 %) wired to the motor"
    extends Boat(redeclare replaceable Subsystems.SolarToElectricalConcept2 energy);
  end Concept2;

  model Concept1MPPT "Concept 1 with an MPPT converter between panels and motor"
    extends Boat(redeclare replaceable Subsystems.SolarToElectricalConcept1MPPT energy);
  end Concept1MPPT;

  model Concept2MPPT "Concept 2 with an MPPT converter between panels and motor"
    extends Boat(redeclare replaceable Subsystems.SolarToElectricalConcept2MPPT energy);
  end Concept2MPPT;

  model WindConcept "A wind-powered boat: the panels replaced by a wind turbine"
    extends Boat(redeclare replaceable Subsystems.WindToElectrical energy);
  end WindConcept;

  model JetConcept "Concept 1 with a water jet instead of the propeller"
    extends Boat(redeclare replaceable Subsystems.ElectricalToThrustJet propulsion);
  end JetConcept;

  model CatamaranConcept "Concept 1's power train on a catamaran"
    extends Boat(redeclare replaceable Subsystems.Catamaran buoyancy);
  end CatamaranConcept;
end SystemsOfInterest;
