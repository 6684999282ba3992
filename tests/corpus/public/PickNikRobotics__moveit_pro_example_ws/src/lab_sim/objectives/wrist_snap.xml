<?xml version="1.0" ?>
<root BTCPP_format="4" main_tree_to_execute="Take Wrist Camera Snapshot">
  <!--//////////-->
  <BehaviorTree
    ID="Take Wrist Camera Snapshot"
    _description="Capture and visualise a pointcloud with the wrist camera"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <!-- Do not clear snapshots first, so we can take multiple snapshots from different angles -->
      <Action
        ID="GetPointCloud"
        topic_name="/wrist_camera/points"
        publisher_timeout_sec="10"
        message_timeout_sec="30"
      />
      <Action ID="SendPointCloudToUI" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Take Wrist Camera Snapshot">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
