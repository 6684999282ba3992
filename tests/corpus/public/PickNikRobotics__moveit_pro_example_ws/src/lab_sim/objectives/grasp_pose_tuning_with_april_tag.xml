<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Grasp Pose Tuning With April Tag">
  <BehaviorTree
    ID="Grasp Pose Tuning With April Tag"
    _description="Moves the gripper to the April Tag and then prompts the user to teleop to a grasp pose. Saves the resulting pose to a YAML file."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence" _collapsed="false">
      <SubTree ID="Open Gripper" _collapsed="true" />
      <!--Be sure that no previous obstacle left in the scene interferes with planning.-->
      <SubTree ID="Clear Previous Obstacles" _collapsed="true" />
      <!--Look at Table, find an april tag.-->
      <SubTree ID="Look at Table" _collapsed="true" />
      <SubTree ID="Take Wrist Camera Snapshot" _collapsed="true" />
      <SubTree
        ID="Take Wrist Camera Image"
        _collapsed="true"
        wrist_camera_image="{wrist_camera_image}"
        wrist_camera_info="{wrist_camera_info}"
        wrist_camera_parameters="{wrist_camera_parameters}"
      />
      <SubTree
        ID="Get AprilTag Pose from Image"
        _collapsed="true"
        image="{wrist_camera_image}"
        camera_info="{wrist_camera_info}"
        parameters="{wrist_camera_parameters}"
        detection_pose="{detection_pose}"
      />
      <Action
        ID="VisualizePose"
        marker_lifetime="0.000000"
        marker_name="detection pose"
        marker_size="0.100000"
        pose="{detection_pose}"
        marker_text=""
      />
      <!--Move in for a closer look.-->
      <Action
        ID="TransformPose"
        output_pose="{view_pose}"
        input_pose="{detection_pose}"
        quaternion_xyzw="1;0;0;0"
        translation_xyz="0;0;0.1"
        marker_lifetime="0.000000"
        marker_size="0.100000"
        marker_text=""
        visualize_pose="false"
      />
      <SubTree
        ID="Plan Move To Pose"
        _collapsed="true"
        target_pose="{view_pose}"
        move_to_pose_solution="{move_to_pose_solution}"
      />
      <SubTree
        ID="Execute MTC Solution"
        _collapsed="true"
        solution="{move_to_pose_solution}"
        controller_names="joint_trajectory_admittance_controller"
        execution_pipeline="jtac"
        admittance_parameters_msg="{admittance_parameters_msg}"
        controller_action_name="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        goal_position_tolerance="{goal_position_tolerance}"
        path_position_tolerance="{path_position_tolerance}"
        absolute_force_torque_threshold="{absolute_force_torque_threshold}"
        goal_duration_tolerance="-1.0"
      />
      <!--Now that we know where the april tag is, prompt the user to position the gripper to pick it up.-->
      <SubTree
        ID="Request Teleoperation"
        _collapsed="true"
        enable_user_interaction="true"
        initial_teleop_mode="4"
        user_interaction_prompt="Teleoperate end effector to grasp pose"
        controller_action_server="/joint_trajectory_admittance_controller/follow_joint_trajectory"
        max_ik_solutions="8"
        max_mtc_solutions="1"
        joint_trajectory_controller_name="joint_trajectory_admittance_controller"
        default_planning_group="manipulator"
        default_ik_frame="grasp_link"
        link_padding="0.01"
        execution_pipeline="jtac"
      />
      <!--Compute the offset from the april tag to the specified gripper pose and save that to yaml.-->
      <SubTree
        ID="Get Transform Frame Pose"
        _collapsed="true"
        requested_frame="grasp_link"
        requested_pose="{gripper_pose}"
      />
      <Action
        ID="CalculatePoseOffset"
        destination_pose="{gripper_pose}"
        source_pose="{detection_pose}"
        source_to_destination_pose="{relative_pose}"
      />
      <Action
        ID="SavePoseStampedToYaml"
        message="{relative_pose}"
        yaml_filename="relative_grasp_pose"
        overwrite="true"
      />
      <!--Now that it is saved to yaml, it can be loaded as a grasp offset. Test with the "Grasp Pose Using Yaml" objective.-->
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Grasp Pose Tuning With April Tag">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
