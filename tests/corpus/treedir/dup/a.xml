<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <SubTree ID="Grasp"/>
  </BehaviorTree>
  <BehaviorTree ID="Grasp">
    <CloseGripper/>
  </BehaviorTree>
</root>
