<root BTCPP_format="4">
  <BehaviorTree ID="Approach">
    <Fallback>
      <IsNear/>
      <MoveTo goal="table"/>
    </Fallback>
  </BehaviorTree>
</root>
