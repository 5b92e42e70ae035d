within Modelica;
package Icons "Empty partial classes used as base classes to mark the role of a class"
  // The package does not extend one of its own children (MSL does), to keep lookup acyclic.

  partial package Package "Marks an ordinary package"
  end Package;

  partial package BasesPackage "Marks a package of base classes"
    extends Modelica.Icons.Package;
  end BasesPackage;

  partial package VariantsPackage "Marks a package of variants of a component"
    extends Modelica.Icons.Package;
  end VariantsPackage;

  partial package InterfacesPackage "Marks a package of connectors and partial models"
    extends Modelica.Icons.Package;
  end InterfacesPackage;

  partial package SourcesPackage "Marks a package of sources"
    extends Modelica.Icons.Package;
  end SourcesPackage;

  partial package SensorsPackage "Marks a package of sensors"
    extends Modelica.Icons.Package;
  end SensorsPackage;

  partial package UtilitiesPackage "Marks a package of utilities"
    extends Modelica.Icons.Package;
  end UtilitiesPackage;

  partial package TypesPackage "Marks a package of type definitions"
    extends Modelica.Icons.Package;
  end TypesPackage;

  partial package FunctionsPackage "Marks a package of functions"
    extends Modelica.Icons.Package;
  end FunctionsPackage;

  partial package IconsPackage "Marks a package of icon classes"
    extends Modelica.Icons.Package;
  end IconsPackage;

  partial package InternalPackage "Marks a package of internal classes"
  end InternalPackage;

  partial package ExamplesPackage "Marks a package of runnable examples"
    extends Modelica.Icons.Package;
  end ExamplesPackage;

  partial model Example "Marks a model that can be simulated as it is"
  end Example;

  partial function Function "Marks a function"
  end Function;

  partial record Record "Marks a record"
  end Record;

  partial class Information "Marks a documentation class"
  end Information;

  partial class UnderConstruction "Marks a class that is not finished"
  end UnderConstruction;

  partial class ObsoleteModel "Marks a class that should no longer be used"
  end ObsoleteModel;

  partial class RoundSensor "Marks a sensor with a round dial"
  end RoundSensor;

  partial class RectangularSensor "Marks a sensor with a linear scale"
  end RectangularSensor;

  annotation(Documentation(info="<html><p>Icon base classes. They declare nothing; in the full library
they carry the graphics. Here they only mark the kind of a class.</p></html>"));
end Icons;
