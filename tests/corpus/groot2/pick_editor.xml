<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="Pick">
  <BehaviorTree ID="Pick" _description="approach, then grasp" _favorite="true">
    <Sequence name="pick" _uid="3" _description="the whole pick">
      <SubTree ID="Approach" _collapsed="true" _fullpath="Approach::7" _uid="4"/>
      <RetryUntilSuccessful num_attempts="2" _uid="5" _collapsed="false">
        <Sequence _uid="6">
          <IsNear _uid="8" _description="within reach of the table"/>
          <CloseGripper force="10" _uid="9"/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="Approach" _description="move to the table unless already there">
    <Fallback _uid="1">
      <IsNear _uid="10"/>
      <MoveTo goal="table" _uid="2"/>
    </Fallback>
  </BehaviorTree>

  <!-- Description of Node Models (used by Groot) -->
  <TreeNodesModel>
    <Condition ID="IsNear" editable="true"/>
    <Action ID="MoveTo" editable="true">
      <input_port name="goal">where to go</input_port>
    </Action>
    <Action ID="CloseGripper" editable="true">
      <input_port name="force" default="5">grip force (N)</input_port>
      <MetadataFields>
        <Metadata subcategory="Grasping"/>
      </MetadataFields>
    </Action>
  </TreeNodesModel>
</root>
