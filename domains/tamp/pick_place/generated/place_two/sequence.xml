<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style sequence, for task `place_two` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm c) (place cube c) (move_arm b) (pick cylinder b) (move_arm d) (place cylinder d) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
      <move_arm region="a"/>
      <pick obj="cube" region="a"/>
      <move_arm region="c"/>
      <place obj="cube" region="c"/>
      <move_arm region="b"/>
      <pick obj="cylinder" region="b"/>
      <move_arm region="d"/>
      <place obj="cylinder" region="d"/>
    </Sequence>
  </BehaviorTree>
</root>
