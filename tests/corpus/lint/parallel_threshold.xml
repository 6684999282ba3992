<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="2" failure_count="1">
      <Work/>
      <AlwaysFailure/>
    </Parallel>
  </BehaviorTree>
</root>
