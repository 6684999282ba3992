<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Pick April Tag Labeled Object With Approval"
>
  <!--//////////-->
  <BehaviorTree
    ID="Pick April Tag Labeled Object With Approval"
    _description="Picks up an object that has an AprilTag marker."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence" _collapsed="false">
      <SubTree ID="Open Gripper" _collapsed="true" />
      <SubTree
        ID="Clear Previous Obstacles"
        name="Clear Previous Obstacles"
        _collapsed="true"
      />
      <SubTree ID="Look at Table" _collapsed="true" />
      <SubTree ID="Take Wrist Camera Snapshot" _collapsed="true" />
      <SubTree
        ID="Take Wrist Camera Image"
        name="Take Wrist Camera Image"
        _collapsed="true"
        wrist_camera_image="{image}"
        wrist_camera_info="{camera_info}"
      />
      <SubTree
        ID="Get AprilTag Pose from Image"
        _collapsed="true"
        image="{image}"
        camera_info="{camera_info}"
        detection_pose="{detection_pose}"
      />
      <Action
        ID="TransformPose"
        output_pose="{offset_pose}"
        input_pose="{detection_pose}"
        quaternion_xyzw="1;0;0;0"
        translation_xyz="0;0;-.015"
        marker_lifetime="0.000000"
        marker_size="0.100000"
        marker_text=""
        visualize_pose="false"
      />
      <Action
        ID="VisualizePose"
        name="VisualizePose"
        marker_text="Grasp Pose"
        marker_name="grasp_pose"
        marker_lifetime="0.000000"
        marker_size="0.100000"
        pose="{offset_pose}"
      />
      <SubTree
        ID="Pick from Pose With Approval"
        _collapsed="true"
        grasp_pose="{offset_pose}"
        approach_distance="0.1"
        retract_xyz="0;0;-0.1"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Pick April Tag Labeled Object With Approval">
      <MetadataFields>
        <Metadata subcategory="Application - Advanced Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
