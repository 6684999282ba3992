<root BTCPP_format="4">
  <BehaviorTree ID="Grasp">
    <Sequence>
      <IsNear/>
      <CloseGripper/>
    </Sequence>
  </BehaviorTree>
</root>
