<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Record Square Trajectory">
  <!--//////////-->
  <BehaviorTree
    ID="Record Square Trajectory"
    _description="Executes a square trajectory, records it, and saved the recording to a YAML file."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Control ID="Parallel" failure_count="1" success_count="1">
        <Decorator ID="KeepRunningUntilFailure">
          <Action
            ID="RecordJointTrajectory"
            joint_state_topic="/joint_states"
            joint_trajectory_message="{joint_trajectory_msg}"
            planning_group_name="manipulator"
            start_recording_service="/start_recording_joint_trajectory"
            stop_recording_service="/stop_recording_joint_trajectory"
            timeout_sec="5.000000"
            joint_space_step="0.01"
          />
        </Decorator>
        <Control ID="Sequence">
          <SubTree
            ID="Move to Waypoint"
            _collapsed="true"
            joint_group_name="manipulator"
            waypoint_name="Look at Base"
          />
          <Action
            ID="CallTriggerService"
            service_name="/start_recording_joint_trajectory"
            response_timeout="3.000000"
            wait_for_server_available_timeout="3.000000"
          />
          <SubTree ID="Move Along Square" _collapsed="true" />
          <Action
            ID="CallTriggerService"
            service_name="/stop_recording_joint_trajectory"
            response_timeout="3.000000"
            wait_for_server_available_timeout="3.000000"
          />
          <Action
            ID="SaveJointTrajectoryToYaml"
            message="{joint_trajectory_msg}"
            yaml_filename="~/user_ws/src/lab_sim/objectives/square_traj"
            overwrite="true"
          />
        </Control>
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Record Square Trajectory">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Advanced Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
