<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style sequence, for task `place_one` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm b) (place cube b) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
      <move_arm region="a"/>
      <pick obj="cube" region="a"/>
      <move_arm region="b"/>
      <place obj="cube" region="b"/>
    </Sequence>
  </BehaviorTree>
</root>
