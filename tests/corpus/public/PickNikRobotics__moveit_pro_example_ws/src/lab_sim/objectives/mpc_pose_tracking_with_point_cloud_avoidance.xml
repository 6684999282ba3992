<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="MPC Pose Tracking With Point Cloud Avoidance"
>
  <!--//////////-->
  <BehaviorTree
    ID="MPC Pose Tracking With Point Cloud Avoidance"
    _description="Uses Model Predictive Control (MPC) to track a target pose while avoiding obstacles represented by a point cloud."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Clear Snapshot" _collapsed="true" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        joint_group_name="manipulator"
        waypoint_name="Look at Base"
      />
      <Action
        ID="GetPointCloud"
        message_out="{point_cloud}"
        message_timeout_sec="5.000000"
        topic_name="/wrist_camera/points"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="base_link"
        pose_stamped="{pose_stamped}"
        position_xyz="0.0;0.2;0.0"
      />
      <Action
        ID="CropPointsInBox"
        crop_box_centroid_pose="{pose_stamped}"
        point_cloud="{point_cloud}"
        point_cloud_cropped="{point_cloud}"
        crop_box_size="0.2;0.2;0.2"
      />
      <Action
        ID="SendPointCloudToUI"
        pcd_topic="/pcd_pointcloud_captures"
        point_cloud="{point_cloud}"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="pinch"
        pose_stamped="{pose_stamped}"
        position_xyz="0;-0.5;0.1"
      />
      <Action
        ID="TransformPoseFrame"
        input_pose="{pose_stamped}"
        output_pose="{pose_stamped}"
        target_frame_id="world"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose"
        marker_size="0.100000"
        pose="{pose_stamped}"
      />
      <Action
        ID="CreateTwistStamped"
        reference_frame="world"
        twist_stamped="{twist_stamped}"
      />
      <Control ID="Fallback">
        <Decorator ID="Timeout" msec="7000">
          <Control ID="Sequence">
            <Action
              ID="SwitchController"
              activate_controllers="joint_trajectory_controller"
            />
            <Action
              ID="MPCPointCloudClearance"
              differentiable="0"
              follow_joint_trajectory_topic="/joint_trajectory_controller/follow_joint_trajectory"
              gradient_num_trajectory="32"
              gradient_spline_points="1.000000"
              horizon="0.1"
              planning_group="manipulator"
              sampling_control_width="0.015000"
              sampling_exploration="0.050000"
              sampling_sample_width="0.010000"
              sampling_spline_points="10.000000"
              set_ctrl_command_to_current_state="true"
              timeout="300"
              timestep="0.010000"
              total_return="{total_return}"
              warmup_iterations="256"
              cartesian_acceleration="100"
              cartesian_acceleration_body="tool_changer"
              cartesian_velocity="100"
              cartesian_velocity_body="tool_changer"
              gripper_site_name="pinch"
              link_sites="base_site"
              max_cartesian_acceleration_goal="500"
              max_cartesian_velocity_goal="0.5"
              mujoco_model="description/simple_scene.xml"
              mujoco_model_package="lab_sim"
              point_cloud="{point_cloud}"
              point_cloud_clearance="1.1"
              safe_distance="0.25"
              target_pose="{pose_stamped}"
              target_twist="{twist_stamped}"
              site_tracking="0.45"
            />
          </Control>
        </Decorator>
        <Action ID="AlwaysSuccess" />
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="MPC Pose Tracking With Point Cloud Avoidance">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - MPC Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
