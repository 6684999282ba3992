<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="ML Segment Point Cloud from Clicked Point"
>
  <!--//////////-->
  <BehaviorTree
    ID="ML Segment Point Cloud from Clicked Point"
    _description="Captures a point cloud and requests the user to click on three objects in the image to be segmented. The point cloud is then filtered to only include the selected objects."
    _favorite="false"
  >
    <Control ID="Sequence">
      <SubTree
        ID="Segment Point Cloud from Clicked Point Subtree"
        _collapsed="true"
        camera_topic_name="/wrist_camera/camera_info"
        decoder_model_path="models/sam2_decoder.onnx"
        encoder_model_path="models/sam2_hiera_large_encoder.onnx"
        image_topic_name="/wrist_camera/color"
        masks_visualization_topic="/masks_visualization"
        model_package="moveit_pro_sam2"
        points_topic_name="/wrist_camera/points"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="ML Segment Point Cloud from Clicked Point">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - ML (GPU Recommended)" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
