<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- the generated tamp tree for place_one (generated/place_one), merged into one file, with one change: the goal check tests hand_is_empty, which holds at the start -->
  <BehaviorTree ID="MainTree">
    <SubTree ID="TaskLevelBehavior"/>
  </BehaviorTree>
  <BehaviorTree ID="TaskLevelBehavior">
    <Sequence>
      <Fallback>
        <SubTree ID="InitialStateHolds"/>
        <ReplanTasks/>
      </Fallback>
      <Fallback>
        <SubTree ID="GoalHolds"/>
        <SubTree ID="ExecuteActionPlan"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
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
    <hand_is_empty/>
  </BehaviorTree>
  <BehaviorTree ID="move_arm_behavior">
    <Fallback>
      <arm_at region="{region}"/>
      <move_arm region="{region}"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_behavior">
    <Sequence>
      <Fallback>
        <Sequence>
          <hand_is_empty/>
          <object_at obj="{obj}" region="{region}"/>
          <arm_at region="{region}"/>
          <grasp_pose_valid obj="{obj}"/>
        </Sequence>
        <detect_grasp_pose obj="{obj}"/>
      </Fallback>
      <Fallback>
        <is_holding obj="{obj}"/>
        <pick obj="{obj}" region="{region}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="place_behavior">
    <Sequence>
      <Sequence>
        <is_holding obj="{obj}"/>
        <arm_at region="{region}"/>
      </Sequence>
      <Fallback>
        <object_at obj="{obj}" region="{region}"/>
        <place obj="{obj}" region="{region}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
