<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `pick` (written by btcheck generate, style tamp) -->
  <BehaviorTree ID="pick_behavior">
    <Sequence>
      <Fallback>
        <Sequence>
          <gripper_free/>
          <drink_in_reach drink="{drink}"/>
          <drink_pose_valid drink="{drink}"/>
        </Sequence>
        <detect_pose drink="{drink}"/>
        <search_storage drink="{drink}"/>
      </Fallback>
      <Fallback>
        <is_holding drink="{drink}"/>
        <pick drink="{drink}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
