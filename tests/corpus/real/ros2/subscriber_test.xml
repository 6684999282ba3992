
  <root BTCPP_format="4">
    <BehaviorTree>
      <Sequence>
        <ReceiveString name="A"/>
        <ReceiveString name="B"/>
        <ReceiveString name="C"/>
      </Sequence>
    </BehaviorTree>
  </root>
 