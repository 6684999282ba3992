<root BTCPP_format="4" main_tree_to_execute="Demo">
  <!-- node names as skill libraries register them: a namespace (bt_demo_skills::Trigger, an
       element name tinyxml2 accepts), a path with a space in an ID (any string BT.CPP takes) -->
  <BehaviorTree ID="Demo">
    <Sequence>
      <bt_demo_skills::IsArmed/>
      <RetryUntilSuccessful num_attempts="2">
        <Action ID="arm/close gripper"/>
      </RetryUntilSuccessful>
      <bt_demo_skills::Trigger/>
    </Sequence>
  </BehaviorTree>
</root>
