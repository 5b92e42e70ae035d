within PlanarMechanics;
package Interfaces "Planar frame connectors and partial models"
  extends Modelica.Icons.InterfacesPackage;
end Interfaces;
