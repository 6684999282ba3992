<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Add Table to Planning Scene">
  <!--//////////-->
  <BehaviorTree
    ID="Add Table to Planning Scene"
    _description=""
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action
        ID="CreatePoseStamped"
        reference_frame="world"
        pose_stamped="{table_pose}"
        position_xyz="-0.076413; 0.97; 0.42;"
      />
      <Action
        ID="AddCollisionBox"
        object_id="virtual_table_top"
        dimensions="2;1;0.1"
        pose="{table_pose}"
        overwrite="true"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Add Table to Planning Scene">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Perception - Planning Scene" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
