<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `serve` (written by btcheck generate, style tamp) -->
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
