<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Go"/>
      <Inverter>
        <AlwaysSuccess/>
      </Inverter>
      <SubTree ID="Go"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Go">
    <Sequence>
      <Ok/>
      <Work/>
    </Sequence>
  </BehaviorTree>
</root>
