<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Push Button With a Trajectory">
  <!--//////////-->
  <BehaviorTree
    ID="Push Button With a Trajectory"
    _description="An example for how to use the JTAC to execute a trajectory with compliance."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Close Gripper" _collapsed="true" />
      <SubTree
        ID="Move to Waypoint"
        _collapsed="true"
        waypoint_name="VFC Start"
        joint_group_name="manipulator"
        controller_names="joint_trajectory_admittance_controller"
        acceleration_scale_factor="1.0"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        link_padding="0.01"
        velocity_scale_factor="1.0"
      />
      <SubTree ID="Take Wrist Camera Snapshot" _collapsed="true" />
      <!--Plan a path to move in straight line towards the button-->
      <Action
        ID="CreatePoseStamped"
        reference_frame="grasp_link"
        pose_stamped="{target_pose}"
        position_xyz="0;0;0.11"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="pose"
        marker_size="0.100000"
        pose="{target_pose}"
      />
      <Action ID="ResetVector" vector="{path}" />
      <Action
        ID="PushBackVector"
        input_vector="{path}"
        element="{target_pose}"
        output_vector="{path}"
      />
      <Action
        ID="PlanCartesianPath"
        blending_radius="0.020000"
        debug_solution="{debug_solution}"
        ik_cartesian_space_density="0.010000"
        ik_joint_space_density="0.100000"
        joint_trajectory_msg="{joint_trajectory_msg}"
        path="{path}"
        planning_group_name="manipulator"
        position_only="true"
        tip_links="grasp_link"
        trajectory_timing="[{mode: time_optimal, velocity_scale_factor: 0.1, acceleration_scale_factor: 0.2}]"
      />
      <!--Activate the JTAC, tare the sensor and execute the trajectory with compliance-->
      <Action
        ID="SwitchController"
        activate_controllers="joint_trajectory_admittance_controller"
      />
      <Action
        ID="CallTriggerService"
        service_name="/joint_trajectory_admittance_controller/zero_fts/tool0"
      />
      <Action
        ID="SetAdmittanceParameters"
        admittance_parameters_msg="{admittance_parameters_msg}"
        config_file_name="push_button_admittance_params.yaml"
      />
      <Action
        ID="ExecuteTrajectory"
        absolute_force_torque_threshold="1000;1000;1000;1000;1000;1000"
        admittance_parameters_msg="{admittance_parameters_msg}"
        goal_position_tolerance="0.001000"
        joint_trajectory_msg="{joint_trajectory_msg}"
        path_position_tolerance="0.25000"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Push Button With a Trajectory">
      <MetadataFields>
        <Metadata subcategory="Motion - Execute" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
