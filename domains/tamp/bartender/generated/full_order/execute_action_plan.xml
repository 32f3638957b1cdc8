<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- written by btcheck generate, style tamp, for task `full_order` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin); Execute ActionPlan and the task's initial-state and goal checks -->
  <include path="go_to_behavior.xml"/>
  <include path="pick_behavior.xml"/>
  <include path="serve_behavior.xml"/>
  <BehaviorTree ID="ExecuteActionPlan">
    <Sequence>
      <SubTree ID="go_to_behavior" name="go_to_1" location="shelf"/>
      <SubTree ID="pick_behavior" name="pick_2" drink="gin"/>
      <SubTree ID="go_to_behavior" name="go_to_3" location="bar"/>
      <SubTree ID="serve_behavior" name="serve_4" drink="gin"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="InitialStateHolds">
    <Sequence>
      <drink_at drink="gin" location="shelf"/>
      <Inverter>
        <is_holding drink="gin"/>
      </Inverter>
    </Sequence>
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
</root>
