<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style ppa, for task `place_one` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm b) (place cube b) -->
  <BehaviorTree ID="MainTree">
    <Fallback>
      <object_at obj="cube" region="b"/>
      <SubTree ID="place_4"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="move_arm_1">
    <Fallback>
      <arm_at region="a"/>
      <move_arm region="a"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_2">
    <Fallback>
      <is_holding obj="cube"/>
      <Sequence>
        <Fallback>
          <arm_at region="a"/>
          <SubTree ID="move_arm_1"/>
        </Fallback>
        <Fallback>
          <Sequence>
            <hand_is_empty/>
            <object_at obj="cube" region="a"/>
            <arm_at region="a"/>
            <grasp_pose_valid obj="cube"/>
          </Sequence>
          <detect_grasp_pose obj="cube"/>
        </Fallback>
        <pick obj="cube" region="a"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="move_arm_3">
    <Fallback>
      <arm_at region="b"/>
      <move_arm region="b"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="place_4">
    <Fallback>
      <object_at obj="cube" region="b"/>
      <Sequence>
        <Fallback>
          <is_holding obj="cube"/>
          <SubTree ID="pick_2"/>
        </Fallback>
        <Fallback>
          <arm_at region="b"/>
          <SubTree ID="move_arm_3"/>
        </Fallback>
        <place obj="cube" region="b"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
