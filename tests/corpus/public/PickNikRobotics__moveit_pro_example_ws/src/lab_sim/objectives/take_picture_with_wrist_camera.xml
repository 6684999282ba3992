<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Take Wrist Camera Image">
  <!--//////////-->
  <BehaviorTree
    ID="Take Wrist Camera Image"
    _description="Loads wrist camera parameters and records color image."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="GetCameraInfo"
        topic_name="/wrist_camera/camera_info"
        message_out="{wrist_camera_info}"
        message_timeout_sec="5.000000"
      />
      <Action
        ID="GetImage"
        topic_name="/wrist_camera/color"
        message_out="{wrist_camera_image}"
        message_timeout_sec="5.000000"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Wrist Camera Image">
      <inout_port name="wrist_camera_image" default="{wrist_camera_image}" />
      <inout_port name="wrist_camera_info" default="{wrist_camera_info}" />
      <MetadataFields>
        <Metadata subcategory="Perception - 2D Image" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
