<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- written by btcheck generate, style tamp, for task `place_two` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm c) (place cube c) (move_arm b) (pick cylinder b) (move_arm d) (place cylinder d); Execute ActionPlan and the task's initial-state and goal checks -->
  <include path="move_arm_behavior.xml"/>
  <include path="pick_behavior.xml"/>
  <include path="place_behavior.xml"/>
  <BehaviorTree ID="ExecuteActionPlan">
    <Sequence>
      <SubTree ID="move_arm_behavior" name="move_arm_1" region="a"/>
      <SubTree ID="pick_behavior" name="pick_2" obj="cube" region="a"/>
      <SubTree ID="move_arm_behavior" name="move_arm_3" region="c"/>
      <SubTree ID="place_behavior" name="place_4" obj="cube" region="c"/>
      <SubTree ID="move_arm_behavior" name="move_arm_5" region="b"/>
      <SubTree ID="pick_behavior" name="pick_6" obj="cylinder" region="b"/>
      <SubTree ID="move_arm_behavior" name="move_arm_7" region="d"/>
      <SubTree ID="place_behavior" name="place_8" obj="cylinder" region="d"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="InitialStateHolds">
    <Sequence>
      <object_at obj="cube" region="a"/>
      <object_at obj="cylinder" region="b"/>
      <hand_is_empty/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="GoalHolds">
    <Sequence>
      <object_at obj="cube" region="c"/>
      <object_at obj="cylinder" region="d"/>
    </Sequence>
  </BehaviorTree>
</root>
