<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Pick up Object">
  <!--//////////-->
  <BehaviorTree
    ID="Pick up Object"
    _description="Pick up an object from a manually defined location"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Clear Snapshot" _collapsed="true" />
      <SubTree ID="Look at Table" _collapsed="true" />
      <!--Take a snapshot so we have a visualization of the objects to use in grasp pose correction-->
      <SubTree ID="Take Wrist Camera Snapshot" _collapsed="true" />
      <SubTree ID="Pick object" _collapsed="true" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Pick up Object">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
