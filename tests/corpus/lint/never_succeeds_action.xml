<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Work/>
      <Open/>
    </Sequence>
  </BehaviorTree>
</root>
