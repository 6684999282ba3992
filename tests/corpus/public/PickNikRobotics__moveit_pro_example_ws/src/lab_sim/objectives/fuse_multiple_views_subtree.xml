<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Fuse Multiple Views Subtree">
  <!--//////////-->
  <BehaviorTree
    ID="Fuse Multiple Views Subtree"
    name="Moves to the three waypoints and returns the merged point cloud from those locations."
    _description="Moves to three different waypoints, captures point clouds, returns the merged point cloud."
    _favorite="false"
  >
    <Control ID="Sequence">
      <SubTree ID="Clear Snapshot" _collapsed="true" />
      <Action ID="SwitchUIPrimaryView" primary_view_name="Visualization" />
      <!--Start a fresh point cloud vector before accumulating snapshots into it.-->
      <Action ID="ResetVector" vector="{point_cloud_vector}" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        joint_group_name="manipulator"
        waypoint_name="{waypoint1}"
      />
      <SubTree
        ID="Add Point Cloud to Vector"
        _collapsed="true"
        point_cloud_vector="{point_cloud_vector}"
        topic_name="/wrist_camera/points"
      />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        joint_group_name="manipulator"
        waypoint_name="{waypoint2}"
      />
      <SubTree
        ID="Add Point Cloud to Vector"
        _collapsed="true"
        point_cloud_vector="{point_cloud_vector}"
        topic_name="/wrist_camera/points"
      />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        joint_group_name="manipulator"
        waypoint_name="{waypoint3}"
      />
      <SubTree
        ID="Add Point Cloud to Vector"
        _collapsed="true"
        point_cloud_vector="{point_cloud_vector}"
        topic_name="/wrist_camera/points"
      />
      <Action
        ID="MergePointClouds"
        grid_resolution_meters="0.010000"
        merged_cloud="{merged_cloud}"
        point_clouds="{point_cloud_vector}"
      />
      <Action
        ID="SendPointCloudToUI"
        point_cloud="{merged_cloud}"
        pcd_topic="/pcd_pointcloud_captures"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Fuse Multiple Views Subtree">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Perception - 3D Point Cloud" />
      </MetadataFields>
      <inout_port name="merged_cloud" default="{merged_cloud}" />
      <inout_port name="waypoint1" default="{waypoint1}" />
      <inout_port name="waypoint2" default="{waypoint2}" />
      <inout_port name="waypoint3" default="{waypoint3}" />
    </SubTree>
  </TreeNodesModel>
</root>
