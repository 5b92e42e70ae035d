within Modelica.Blocks;
package Icons "Icon base classes for blocks"
  extends Modelica.Icons.IconsPackage;

  partial block Block "Marks an input/output block"
  end Block;

  partial block BooleanBlock "Marks a block with Boolean signals"
  end BooleanBlock;

  partial block IntegerBlock "Marks a block with Integer signals"
  end IntegerBlock;

  partial block PartialBooleanBlock "Marks a logical block"
  end PartialBooleanBlock;
end Icons;
