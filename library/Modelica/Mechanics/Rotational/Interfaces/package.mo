within Modelica.Mechanics.Rotational;
package Interfaces "Rotational flanges and partial models"
  extends Modelica.Icons.InterfacesPackage;
end Interfaces;
