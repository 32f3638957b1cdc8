<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `place` (written by btcheck generate, style tamp) -->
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
