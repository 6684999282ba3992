<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Reflect Poses Subtree">
  <!--//////////-->
  <BehaviorTree
    ID="Reflect Poses Subtree"
    name=""
    _description="Takes a set of poses, transforms each pose around an axis, and returns the combined set."
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action ID="ResetPoseStampedVector" vector="{output_poses}" />
      <Decorator
        ID="ForEach"
        index="{index}"
        out="{single_pose}"
        vector_in="{input_poses}"
      >
        <Control ID="Sequence">
          <Action
            ID="PushBackVector"
            input_vector="{output_poses}"
            element="{single_pose}"
            output_vector="{output_poses}"
          />
          <Action
            ID="TransformPose"
            input_pose="{single_pose}"
            output_pose="{rotated_pose}"
            translation_xyz="0;0;0"
            quaternion_xyzw="{reflection_axis}"
          />
          <Action
            ID="PushBackVector"
            input_vector="{output_poses}"
            element="{rotated_pose}"
            output_vector="{output_poses}"
          />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Reflect Poses Subtree">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Vector Handling" />
      </MetadataFields>
      <inout_port name="input_poses" default="{input_poses}" />
      <inout_port name="output_poses" default="{output_poses}" />
      <inout_port name="reflection_axis" default="{reflection_axis}" />
    </SubTree>
  </TreeNodesModel>
</root>
