within Modelica.Mechanics.Rotational.Interfaces;
partial model PartialTwoFlanges "Component with two rotational flanges"
  Flange_a flange_a "Driving flange";
  Flange_b flange_b "Driven flange";
end PartialTwoFlanges;
