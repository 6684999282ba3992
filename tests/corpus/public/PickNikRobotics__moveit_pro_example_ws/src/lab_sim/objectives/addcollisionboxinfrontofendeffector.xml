<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="AddCollisionBoxInFrontOfEndEffector"
>
  <!--//////////-->
  <BehaviorTree
    ID="AddCollisionBoxInFrontOfEndEffector"
    _description="Adds a collision box in front of the end effector with the specified ID, dimensions and offset."
    _favorite="false"
    name=""
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="CreatePoseStamped"
        reference_frame="grasp_link"
        pose_stamped="{pose_stamped}"
        position_xyz="{offset}"
      />
      <Action
        ID="AddCollisionBox"
        object_id="{object_id}"
        dimensions="{dimensions}"
        pose="{pose_stamped}"
        overwrite="true"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="AddCollisionBoxInFrontOfEndEffector">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Perception - Planning Scene" />
      </MetadataFields>
      <inout_port
        name="dimensions"
        default="0.3;0.3;0.3"
        type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;"
      />
      <inout_port name="object_id" default="" type="std::string" />
      <inout_port
        name="offset"
        default="0;0;0.1"
        type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;"
      />
    </SubTree>
  </TreeNodesModel>
</root>
