<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- written by btcheck generate, style tamp, for task `place_one` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm b) (place cube b); Execute ActionPlan and the task's initial-state and goal checks -->
  <include path="move_arm_behavior.xml"/>
  <include path="pick_behavior.xml"/>
  <include path="place_behavior.xml"/>
  <BehaviorTree ID="ExecuteActionPlan">
    <Sequence>
      <SubTree ID="move_arm_behavior" name="move_arm_1" region="a"/>
      <SubTree ID="pick_behavior" name="pick_2" obj="cube" region="a"/>
      <SubTree ID="move_arm_behavior" name="move_arm_3" region="b"/>
      <SubTree ID="place_behavior" name="place_4" obj="cube" region="b"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="InitialStateHolds">
    <Sequence>
      <object_at obj="cube" region="a"/>
      <hand_is_empty/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="GoalHolds">
    <object_at obj="cube" region="b"/>
  </BehaviorTree>
</root>
