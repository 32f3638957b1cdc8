<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `go_to` (written by btcheck generate, style tamp) -->
  <BehaviorTree ID="go_to_behavior">
    <Fallback>
      <robot_at location="{location}"/>
      <go_to location="{location}"/>
    </Fallback>
  </BehaviorTree>
</root>
