<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetBlackboard output_key="target" value="A"/>
      <Work goal="{target}"/>
    </Sequence>
  </BehaviorTree>
</root>
