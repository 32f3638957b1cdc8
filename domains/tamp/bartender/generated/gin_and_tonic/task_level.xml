<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- Task Level behavior (written by btcheck generate, style tamp): the same for every problem -->
  <include path="execute_action_plan.xml"/>
  <BehaviorTree ID="MainTree">
    <SubTree ID="TaskLevelBehavior"/>
  </BehaviorTree>
  <BehaviorTree ID="TaskLevelBehavior">
    <Sequence>
      <Fallback>
        <SubTree ID="InitialStateHolds"/>
        <ReplanTasks/>
      </Fallback>
      <Fallback>
        <SubTree ID="GoalHolds"/>
        <SubTree ID="ExecuteActionPlan"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
