within Modelica.Mechanics.Translational;
package Interfaces "Translational flanges and partial models"
  extends Modelica.Icons.InterfacesPackage;
end Interfaces;
