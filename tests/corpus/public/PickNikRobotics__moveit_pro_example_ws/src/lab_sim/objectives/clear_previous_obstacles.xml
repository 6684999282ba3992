<?xml version="1.0" ?>
<root BTCPP_format="4" main_tree_to_execute="Clear Previous Obstacles">
  <!-- ////////// -->
  <BehaviorTree
    ID="Clear Previous Obstacles"
    _description="Clear previous scene obstacles"
    _favorite="false"
  >
    <Control ID="Sequence" name="Setup">
      <Action ID="ClearSnapshot" />
      <SubTree ID="Reset Planning Scene" _collapsed="true" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Clear Previous Obstacles">
      <MetadataFields>
        <Metadata subcategory="Perception - Scene Constraints" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
