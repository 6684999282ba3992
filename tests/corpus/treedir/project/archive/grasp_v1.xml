<root BTCPP_format="4">
  <!-- an older Grasp in a subfolder: an application's directory_iterator does not enter it,
       so it is never registered (registered, its ID would clash with grasp.xml's) -->
  <BehaviorTree ID="Grasp">
    <CloseGripper/>
  </BehaviorTree>
</root>
