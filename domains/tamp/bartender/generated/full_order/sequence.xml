<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style sequence, for task `full_order` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
      <go_to location="shelf"/>
      <pick drink="gin"/>
      <go_to location="bar"/>
      <serve drink="gin"/>
    </Sequence>
  </BehaviorTree>
</root>
