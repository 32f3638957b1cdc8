<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style ppa, for task `place_two` of domain `tamp_pick_place`; plan: (move_arm a) (pick cube a) (move_arm c) (place cube c) (move_arm b) (pick cylinder b) (move_arm d) (place cylinder d) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <object_at obj="cube" region="c"/>
        <SubTree ID="place_4"/>
      </Fallback>
      <Fallback>
        <object_at obj="cylinder" region="d"/>
        <SubTree ID="place_8"/>
      </Fallback>
    </Sequence>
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
      <arm_at region="c"/>
      <move_arm region="c"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="place_4">
    <Fallback>
      <Sequence>
        <object_at obj="cube" region="c"/>
        <hand_is_empty/>
      </Sequence>
      <Sequence>
        <Fallback>
          <is_holding obj="cube"/>
          <SubTree ID="pick_2"/>
        </Fallback>
        <Fallback>
          <arm_at region="c"/>
          <SubTree ID="move_arm_3"/>
        </Fallback>
        <place obj="cube" region="c"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="move_arm_5">
    <Fallback>
      <arm_at region="b"/>
      <move_arm region="b"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_6">
    <Fallback>
      <is_holding obj="cylinder"/>
      <Sequence>
        <hand_is_empty/>
        <Fallback>
          <arm_at region="b"/>
          <SubTree ID="move_arm_5"/>
        </Fallback>
        <Fallback>
          <Sequence>
            <hand_is_empty/>
            <object_at obj="cylinder" region="b"/>
            <arm_at region="b"/>
            <grasp_pose_valid obj="cylinder"/>
          </Sequence>
          <detect_grasp_pose obj="cylinder"/>
        </Fallback>
        <pick obj="cylinder" region="b"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="move_arm_7">
    <Fallback>
      <arm_at region="d"/>
      <move_arm region="d"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="place_8">
    <Fallback>
      <object_at obj="cylinder" region="d"/>
      <Sequence>
        <Fallback>
          <is_holding obj="cylinder"/>
          <SubTree ID="pick_6"/>
        </Fallback>
        <Fallback>
          <arm_at region="d"/>
          <SubTree ID="move_arm_7"/>
        </Fallback>
        <place obj="cylinder" region="d"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
