<root BTCPP_format="4">
  <BehaviorTree ID="Grasp">
    <RetryUntilSuccessful num_attempts="2">
      <Sequence>
        <IsNear/>
        <CloseGripper/>
      </Sequence>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
