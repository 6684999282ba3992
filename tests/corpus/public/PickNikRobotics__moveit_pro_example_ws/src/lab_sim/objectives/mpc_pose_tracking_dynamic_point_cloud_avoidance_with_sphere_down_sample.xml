<?xml version="1.0" encoding="UTF-8" ?>
<root
  BTCPP_format="4"
  main_tree_to_execute="MPC Pose Tracking Dynamic Point Cloud Avoidance with Sphere Down Sample"
>
  <BehaviorTree
    ID="MPC Pose Tracking Dynamic Point Cloud Avoidance with Sphere Down Sample"
    _description="Example of end effector avoiding a moving point cloud that is down-sampled with spheres."
    _favorite="false"
  >
    <Control ID="Sequence">
      <SubTree ID="Clear Snapshot" _collapsed="true" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        waypoint_name="Home"
        joint_group_name="manipulator"
      />
      <SubTree ID="Create PCL Poses Vector" _collapsed="true" />
      <SubTree
        ID="ComputeLinkPoseFromWaypoint"
        _collapsed="true"
        link_pose="{link_pose}"
      />
      <Decorator ID="ForEach" vector_in="{target_poses}" out="{pose_stamped}">
        <Control ID="Sequence">
          <Action ID="VisualizePose" pose="{pose_stamped}" />
          <Action ID="BreakpointSubscriber" _skipIf="true" />
          <SubTree
            ID="LoadAndVisualizePointCloud"
            _collapsed="false"
            input_pose="{pose_stamped}"
            transform_cloud="{output_cloud}"
          />
          <SubTree
            ID="GetPoseAtGripperandDisplay"
            _collapsed="false"
            output_pose="{gripper_pose}"
          />
          <Action
            ID="CreateCollisionSpheresAtClosestPoints"
            closest_point_count="300"
            collision_object="{collision_object}"
            filter_cylinder_height="3.0"
            filter_cylinder_radius="3.0"
            point_cloud="{output_cloud}"
            reference_pose="{gripper_pose}"
            sphere_radius="0.1"
            debug_output_markers="true"
            marker_scale_xyz="{marker_scale_xyz2}"
            marker_poses="{marker_poses2}"
          />
          <Action
            ID="CreateTwistStamped"
            reference_frame="world"
            twist_stamped="{twist_stamped}"
          />
          <Action
            ID="PublishMarkers"
            marker_type="sphere"
            marker_namespace="obstacles2"
            marker_scale_xyz="{marker_scale_xyz2}"
            marker_poses="{marker_poses2}"
          />
          <Control ID="Fallback">
            <Decorator ID="Timeout" msec="7000">
              <Control ID="Sequence">
                <Action
                  ID="SwitchController"
                  activate_controllers="joint_trajectory_controller"
                />
                <Action
                  ID="MPCSphereClearance"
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
                  timestep="0.010000"
                  total_return="{total_return}"
                  cartesian_acceleration="100"
                  cartesian_acceleration_body="tool_changer"
                  cartesian_velocity="100"
                  cartesian_velocity_body="tool_changer"
                  collision_sphere_object="{collision_object}"
                  gripper_site_name="pinch"
                  max_cartesian_acceleration_goal="500"
                  max_cartesian_velocity_goal="0.5"
                  mujoco_model="description/simple_scene.xml"
                  mujoco_model_package="lab_sim"
                  safe_distance="0.25"
                  sphere_clearance="1.0"
                  target_pose="{link_pose}"
                  target_twist="{twist_stamped}"
                  warmup_iterations="256"
                  timeout="300"
                  site_tracking="0.2"
                  link_sites="attachment_site"
                />
              </Control>
            </Decorator>
            <Action ID="AlwaysSuccess" />
          </Control>
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree
      ID="MPC Pose Tracking Dynamic Point Cloud Avoidance with Sphere Down Sample"
    >
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - MPC Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
