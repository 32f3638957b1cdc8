<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `pick` (written by btcheck generate, style tamp) -->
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
</root>
