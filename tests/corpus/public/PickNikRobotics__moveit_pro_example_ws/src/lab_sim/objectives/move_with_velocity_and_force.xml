<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Push Button">
  <BehaviorTree
    ID="Push Button"
    _description="An example for how to use the VFC to move with a velocity / force reference until it collides"
    _favorite="true"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Close Gripper" _collapsed="true" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        waypoint_name="VFC Start"
        joint_group_name="manipulator"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        execution_pipeline="jtac"
        link_padding="0.01"
        seed="0"
        velocity_scale_factor="1.0"
      />
      <Action
        ID="SwitchController"
        activate_controllers="velocity_force_controller"
        controller_switch_action_name="/controller_manager/switch_controller"
        timeout="-1.000000"
        activate_asap="true"
        strictness="1"
        controller_list_action_name="/controller_manager/list_controllers"
        automatic_deactivation="true"
        automatic_activation="true"
        deactivate_controllers=""
      />
      <Action
        ID="CallTriggerService"
        service_name="/velocity_force_controller/zero_fts"
        response_timeout="3.000000"
        wait_for_server_available_timeout="3.000000"
      />
      <Action
        ID="CreateWrenchStamped"
        wrench_stamped="{desired_wrench}"
        reference_frame="grasp_link"
        torque_xyz="0;0;0"
        force_xyz="0;0;0"
      />
      <Action
        ID="CreateTwistStamped"
        reference_frame="grasp_link"
        twist_stamped="{desired_twist}"
        angular_velocity_xyz="0;0;0"
        linear_velocity_xyz="0.0;0;0.05"
      />
      <Action
        ID="CreatePoseStamped"
        reference_frame="grasp_link"
        pose_stamped="{initial_pose}"
        orientation_xyzw="0.000000;0.000000;0.000000;1.000000"
        position_xyz="0.000000;0.000000;0.000000"
      />
      <Action
        ID="TransformPoseFrame"
        output_pose="{initial_pose}"
        input_pose="{initial_pose}"
        target_frame_id="world"
      />
      <Control ID="Parallel" failure_count="1" success_count="1">
        <Action
          ID="ForceExceedsThreshold"
          minimum_consecutive_wrench_values="5"
          wrench_frame_name="tool0"
          hand_frame_name="grasp_link"
          force_threshold="20"
          wrench_topic_name="/force_torque_sensor_broadcaster/wrench"
        />
        <Control ID="Sequence" name="Sequence">
          <Action
            ID="UnpackTwistStampedMessage"
            name="UnpackTwistStampedMessage"
            twist="{twist}"
            header="{header}"
            twist_stamped="{desired_twist}"
          />
          <Action
            ID="UnpackWrenchStampedMessage"
            name="UnpackWrenchStampedMessage"
            wrench="{wrench}"
            header="{header}"
            wrench_stamped="{desired_wrench}"
          />
          <Action
            ID="PublishVelocityForceCommand"
            force_controlled_axes="0;0;0;0;0;0"
            wrench_gain="0.01"
            velocity_controlled_axes="0;0;1;0;0;0"
            publish_rate="50"
            wrench="{wrench}"
            twist="{twist}"
            velocity_force_controller_command_topic="/velocity_force_controller/command"
          />
        </Control>
      </Control>
      <SubTree
        ID="Force Relaxation"
        name="Force Relaxation"
        _collapsed="true"
        relaxation_time_ms="500"
        tip_link="grasp_link"
        wrench_gain="0.01"
      />
      <!--Relax the arm for 500ms to just stay in contact without applying force.-->
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        joint_group_name="manipulator"
        waypoint_name="Look at Table"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        controller_names="joint_trajectory_admittance_controller"
        execution_pipeline="jtac"
        link_padding="0.01"
        seed="0"
        velocity_scale_factor="1.0"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Push Button">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
