<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `move_arm` (written by btcheck generate, style tamp) -->
  <BehaviorTree ID="move_arm_behavior">
    <Fallback>
      <arm_at region="{region}"/>
      <move_arm region="{region}"/>
    </Fallback>
  </BehaviorTree>
</root>
