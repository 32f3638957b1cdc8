<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `detect_pose` (written by btcheck generate, style tamp) -->
  <BehaviorTree ID="detect_pose_behavior">
    <Sequence>
      <drink_in_reach drink="{drink}"/>
      <Fallback>
        <drink_pose_valid drink="{drink}"/>
        <detect_pose drink="{drink}"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
