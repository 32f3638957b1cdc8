<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- written by btcheck generate, style tamp, for task `gin_and_tonic` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin) (search_storage tonic) (pick tonic) (go_to bar) (serve tonic); Execute ActionPlan and the task's initial-state and goal checks -->
  <include path="go_to_behavior.xml"/>
  <include path="pick_behavior.xml"/>
  <include path="serve_behavior.xml"/>
  <include path="search_storage_behavior.xml"/>
  <BehaviorTree ID="ExecuteActionPlan">
    <Sequence>
      <SubTree ID="go_to_behavior" name="go_to_1" location="shelf"/>
      <SubTree ID="pick_behavior" name="pick_2" drink="gin"/>
      <SubTree ID="go_to_behavior" name="go_to_3" location="bar"/>
      <SubTree ID="serve_behavior" name="serve_4" drink="gin"/>
      <SubTree ID="search_storage_behavior" name="search_storage_5" drink="tonic"/>
      <SubTree ID="pick_behavior" name="pick_6" drink="tonic"/>
      <SubTree ID="go_to_behavior" name="go_to_7" location="bar"/>
      <SubTree ID="serve_behavior" name="serve_8" drink="tonic"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="InitialStateHolds">
    <Sequence>
      <drink_at drink="gin" location="shelf"/>
      <drink_at drink="tonic" location="fridge"/>
      <Inverter>
        <is_holding drink="gin"/>
      </Inverter>
      <Inverter>
        <is_holding drink="tonic"/>
      </Inverter>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="GoalHolds">
    <Sequence>
      <Fallback>
        <drink_served drink="gin"/>
        <Sequence>
          <drink_sold_out drink="gin"/>
          <customer_informed drink="gin"/>
        </Sequence>
      </Fallback>
      <Fallback>
        <drink_served drink="tonic"/>
        <Sequence>
          <drink_sold_out drink="tonic"/>
          <customer_informed drink="tonic"/>
        </Sequence>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
