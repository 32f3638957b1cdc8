<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <!-- written by btcheck generate, style sequence, for task `gin_and_tonic` of domain `tamp_bartender`; plan: (go_to shelf) (pick gin) (go_to bar) (serve gin) (search_storage tonic) (pick tonic) (go_to bar) (serve tonic) -->
  <BehaviorTree ID="MainTree">
    <Sequence>
      <go_to location="shelf"/>
      <pick drink="gin"/>
      <go_to location="bar"/>
      <serve drink="gin"/>
      <search_storage drink="tonic"/>
      <pick drink="tonic"/>
      <go_to location="bar"/>
      <serve drink="tonic"/>
    </Sequence>
  </BehaviorTree>
</root>
