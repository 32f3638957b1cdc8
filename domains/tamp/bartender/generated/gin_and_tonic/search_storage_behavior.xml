<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4">
  <!-- Action Level behavior of `search_storage` (written by btcheck generate, style tamp) -->
  <BehaviorTree ID="search_storage_behavior">
    <search_storage drink="{drink}"/>
  </BehaviorTree>
</root>
