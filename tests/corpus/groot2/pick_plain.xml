<root BTCPP_format="4" main_tree_to_execute="Pick">
  <BehaviorTree ID="Pick">
    <Sequence name="pick">
      <SubTree ID="Approach"/>
      <RetryUntilSuccessful num_attempts="2">
        <Sequence>
          <IsNear/>
          <CloseGripper force="10"/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="Approach">
    <Fallback>
      <IsNear/>
      <MoveTo goal="table"/>
    </Fallback>
  </BehaviorTree>
</root>
