<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Work/>
      <RetryUntilSuccessful num_attempts="-1">
        <Open/>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>
