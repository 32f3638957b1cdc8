<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style ppa, for task `gin_and_tonic` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin) (search_storage tonic) (pick tonic) (go_to bar) (serve tonic) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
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
      <Fallback>
        <Fallback>
          <drink_served drink="tonic"/>
          <Sequence>
            <drink_sold_out drink="tonic"/>
            <customer_informed drink="tonic"/>
          </Sequence>
        </Fallback>
        <SubTree ID="serve_8"/>
      </Fallback>
    </Sequence>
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
  <BehaviorTree ID="search_storage_5">
    <Fallback>
      <Sequence>
        <drink_pose_valid drink="tonic"/>
        <robot_at location="fridge"/>
      </Sequence>
      <search_storage drink="tonic"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="pick_6">
    <Fallback>
      <is_holding drink="tonic"/>
      <Sequence>
        <Fallback>
          <drink_in_reach drink="tonic"/>
          <SubTree ID="search_storage_5"/>
        </Fallback>
        <drink_pose_valid drink="tonic"/>
        <Fallback>
          <Sequence>
            <gripper_free/>
            <drink_in_reach drink="tonic"/>
            <drink_pose_valid drink="tonic"/>
          </Sequence>
          <detect_pose drink="tonic"/>
          <search_storage drink="tonic"/>
        </Fallback>
        <pick drink="tonic"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="go_to_7">
    <Fallback>
      <robot_at location="bar"/>
      <go_to location="bar"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="serve_8">
    <Fallback>
      <drink_served drink="tonic"/>
      <Sequence>
        <Fallback>
          <is_holding drink="tonic"/>
          <SubTree ID="pick_6"/>
        </Fallback>
        <Fallback>
          <robot_at location="bar"/>
          <SubTree ID="go_to_7"/>
        </Fallback>
        <serve drink="tonic"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
