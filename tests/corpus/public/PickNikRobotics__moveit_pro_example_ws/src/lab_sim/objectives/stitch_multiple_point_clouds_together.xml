<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="Stitch Multiple Point Clouds Together"
>
  <BehaviorTree
    ID="Stitch Multiple Point Clouds Together"
    _description="Multi-view inspection routine: Captures images and point clouds from multiple viewpoints for 3D reconstruction or quality inspection"
    _favorite="false"
  >
    <Control ID="Sequence">
      <!--Initialize visualization and point cloud vector-->
      <SubTree ID="Clear Snapshot" />
      <Action ID="SwitchUIPrimaryView" primary_view_name="Visualization" />
      <!--Initialize empty point cloud vector-->
      <Action ID="Script" code="cloud_count := 0" />
      <!--Create inspection viewpoints around target area-->
      <Action
        ID="CreatePoseStamped"
        orientation_xyzw="0;-1;0;0"
        position_xyz="0.0;0.5;0.8"
        pose_stamped="{pose1}"
        reference_frame="world"
      />
      <Action ID="ResetVector" vector="{inspection_poses}" />
      <Action
        ID="PushBackVector"
        input_vector="{inspection_poses}"
        element="{pose1}"
        output_vector="{inspection_poses}"
      />
      <Action
        ID="CreatePoseStamped"
        orientation_xyzw="0;-1;0;0"
        position_xyz="0.3;0.4;0.8"
        pose_stamped="{pose2}"
        reference_frame="world"
      />
      <Action
        ID="PushBackVector"
        input_vector="{inspection_poses}"
        element="{pose2}"
        output_vector="{inspection_poses}"
      />
      <Action
        ID="CreatePoseStamped"
        orientation_xyzw="0;-1;0;0"
        position_xyz="0.6;0.5;0.8"
        pose_stamped="{pose3}"
        reference_frame="world"
      />
      <Action
        ID="PushBackVector"
        input_vector="{inspection_poses}"
        element="{pose3}"
        output_vector="{inspection_poses}"
      />
      <!--Use ForEachUntilSuccess to find first reachable inspection point (but don't execute yet)-->
      <Decorator
        ID="ForEachUntilSuccess"
        vector_in="{inspection_poses}"
        out="{reachable_pose}"
        index="{pose_index}"
      >
        <Control ID="Sequence">
          <Action
            ID="InitializeMTCTask"
            task="{mtc_task}"
            task_id="reach_test"
          />
          <Action ID="SetupMTCCurrentState" task="{mtc_task}" />
          <Action
            ID="SetupMTCPlanToPose"
            planning_group_name="manipulator"
            ik_frame="grasp_link"
            target_pose="{reachable_pose}"
            task="{mtc_task}"
          />
          <Action
            ID="PlanMTCTask"
            solution="{first_solution}"
            task="{mtc_task}"
          />
        </Control>
      </Decorator>
      <!--Convert solution for trajectory analysis/logging-->
      <Action
        ID="ConvertMtcSolutionToJointTrajectory"
        solution="{first_solution}"
        joint_trajectory="{joint_traj}"
      />
      <!--Use ForEach to visit all inspection points and gather data-->
      <Action ID="ResetVector" vector="{point_cloud_vector}" />
      <Decorator
        ID="ForEach"
        vector_in="{inspection_poses}"
        out="{current_pose}"
        index="{capture_index}"
      >
        <Control ID="Sequence">
          <!--Move to inspection point-->
          <Action ID="InitializeMTCTask" task="{move_task}" task_id="inspect" />
          <Action ID="SetupMTCCurrentState" task="{move_task}" />
          <Action
            ID="SetupMTCPlanToPose"
            planning_group_name="manipulator"
            ik_frame="grasp_link"
            target_pose="{current_pose}"
            task="{move_task}"
          />
          <Action
            ID="PlanMTCTask"
            solution="{move_solution}"
            task="{move_task}"
          />
          <SubTree ID="Execute MTC Solution" solution="{move_solution}" />
          <!--Visualize current inspection point-->
          <Action
            ID="VisualizePose"
            marker_name="inspection_point"
            pose="{current_pose}"
            marker_lifetime="10.0"
            marker_size="0.05"
          />
          <!--Capture and save inspection image-->
          <Action
            ID="GetImage"
            topic_name="/wrist_camera/color"
            message_out="{image}"
            message_timeout_sec="5.0"
          />
          <Action
            ID="SaveImageToFile"
            image="{image}"
            file_path="/tmp/inspection_image.png"
          />
          <!--Capture point cloud for 3D reconstruction-->
          <Action ID="Script" code="cloud_count := cloud_count + 1" />
          <Action
            ID="GetPointCloud"
            topic_name="/wrist_camera/points"
            message_out="{current_cloud}"
            message_timeout_sec="5.0"
          />
          <Action
            ID="TransformPointCloudFrame"
            input_cloud="{current_cloud}"
            output_cloud="{transformed_cloud}"
            target_frame="world"
          />
          <Action
            ID="PushBackVector"
            input_vector="{point_cloud_vector}"
            element="{transformed_cloud}"
            output_vector="{point_cloud_vector}"
          />
          <!--Debug: publish individual cloud and current vector size-->
          <Action
            ID="SendPointCloudToUI"
            point_cloud="{transformed_cloud}"
            pcd_topic="/pcd_individual_capture"
          />
        </Control>
      </Decorator>
      <!--Merge all point clouds for complete 3D view-->
      <Action
        ID="MergePointClouds"
        grid_resolution_meters="0.005"
        merged_cloud="{merged_cloud}"
        point_clouds="{point_cloud_vector}"
        align_point_clouds="false"
      />
      <!--Publish merged point cloud to UI for visualization-->
      <Action
        ID="SendPointCloudToUI"
        point_cloud="{merged_cloud}"
        pcd_topic="/pcd_pointcloud_captures"
      />
      <!--Demonstrate SetupMTCFromSolution for repeatable inspection routine-->
      <Action
        ID="InitializeMTCTask"
        task="{replay_task}"
        task_id="repeat_inspection"
      />
      <Action
        ID="SetupMTCFromSolution"
        task="{replay_task}"
        solution="{first_solution}"
      />
      <Action
        ID="PlanMTCTask"
        solution="{replay_solution}"
        task="{replay_task}"
      />
      <SubTree ID="Execute MTC Solution" solution="{replay_solution}" />
      <!--Return to home position-->
      <SubTree
        ID="Move to Waypoint"
        waypoint_name="Look at Table"
        joint_group_name="manipulator"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Stitch Multiple Point Clouds Together">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
        <Metadata runnable="true" />
      </MetadataFields>
      <!--Output ports-->
      <inout_port name="current_cloud" default="{current_cloud}" />
      <inout_port name="current_pose" default="{current_pose}" />
      <inout_port name="first_solution" default="{first_solution}" />
      <inout_port name="image" default="{image}" />
      <inout_port name="inspection_poses" default="{inspection_poses}" />
      <inout_port name="joint_traj" default="{joint_traj}" />
      <inout_port name="merged_cloud" default="{merged_cloud}" />
      <inout_port name="move_solution" default="{move_solution}" />
      <inout_port name="point_cloud_vector" default="{point_cloud_vector}" />
      <inout_port name="reachable_pose" default="{reachable_pose}" />
      <inout_port name="replay_solution" default="{replay_solution}" />
      <inout_port name="transformed_cloud" default="{transformed_cloud}" />
    </SubTree>
  </TreeNodesModel>
</root>
