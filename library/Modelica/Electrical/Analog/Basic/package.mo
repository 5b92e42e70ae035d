within Modelica.Electrical.Analog;
package Basic "Basic analog elements: ground, resistor, conductor, capacitor, inductor, electromechanical converters"
  extends Modelica.Icons.Package;
end Basic;
