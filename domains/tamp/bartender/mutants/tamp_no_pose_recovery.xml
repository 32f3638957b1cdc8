<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- the generated tamp tree for full_order (generated/full_order), merged into one file, with one change: pick has no recovery -->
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
      <SubTree ID="go_to_behavior" name="go_to_1" location="shelf"/>
      <SubTree ID="pick_behavior" name="pick_2" drink="gin"/>
      <SubTree ID="go_to_behavior" name="go_to_3" location="bar"/>
      <SubTree ID="serve_behavior" name="serve_4" drink="gin"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="InitialStateHolds">
    <drink_at drink="gin" location="shelf"/>
  </BehaviorTree>
  <BehaviorTree ID="GoalHolds">
    <Fallback>
      <drink_served drink="gin"/>
      <Sequence>
        <drink_sold_out drink="gin"/>
        <customer_informed drink="gin"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="go_to_behavior">
    <Fallback>
      <robot_at location="{location}"/>
      <go_to location="{location}"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_behavior">
    <Sequence>
      <Sequence>
        <gripper_free/>
        <drink_in_reach drink="{drink}"/>
        <drink_pose_valid drink="{drink}"/>
      </Sequence>
      <Fallback>
        <is_holding drink="{drink}"/>
        <pick drink="{drink}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="serve_behavior">
    <Sequence>
      <Sequence>
        <is_holding drink="{drink}"/>
        <robot_at location="bar"/>
      </Sequence>
      <Fallback>
        <drink_served drink="{drink}"/>
        <serve drink="{drink}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
