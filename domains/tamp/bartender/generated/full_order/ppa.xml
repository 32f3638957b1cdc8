<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style ppa, for task `full_order` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin) -->
  <BehaviorTree ID="MainTree">
    <Fallback>
      <Fallback>
        <drink_served drink="gin"/>
        <Sequence>
          <drink_sold_out drink="gin"/>
          <customer_informed drink="gin"/>
        </Sequence>
      </Fallback>
      <SubTree ID="serve_4"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="go_to_1">
    <Fallback>
      <robot_at location="shelf"/>
      <go_to location="shelf"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_2">
    <Fallback>
      <is_holding drink="gin"/>
      <Sequence>
        <Fallback>
          <drink_in_reach drink="gin"/>
          <SubTree ID="go_to_1"/>
        </Fallback>
        <Fallback>
          <Sequence>
            <gripper_free/>
            <drink_in_reach drink="gin"/>
            <drink_pose_valid drink="gin"/>
          </Sequence>
          <detect_pose drink="gin"/>
          <search_storage drink="gin"/>
        </Fallback>
        <pick drink="gin"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="go_to_3">
    <Fallback>
      <robot_at location="bar"/>
      <go_to location="bar"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="serve_4">
    <Fallback>
      <drink_served drink="gin"/>
      <Sequence>
        <Fallback>
          <is_holding drink="gin"/>
          <SubTree ID="pick_2"/>
        </Fallback>
        <Fallback>
          <robot_at location="bar"/>
          <SubTree ID="go_to_3"/>
        </Fallback>
        <serve drink="gin"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
