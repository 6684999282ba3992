<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback>
      <AlwaysSuccess/>
      <Sequence>
        <Ok/>
        <Recover/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
