within PlanarMechanics;
package Examples "Runnable examples with analytic answers (tests/e2e/test_planar.py checks them)"
  extends Modelica.Icons.ExamplesPackage;
end Examples;
