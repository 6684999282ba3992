<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Playback Square Trajectory">
  <!--//////////-->
  <BehaviorTree
    ID="Playback Square Trajectory"
    _description="Loads and plays a JointTrajectory of the end-effector moving in a square trajectory."
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <Action
        ID="LoadJointTrajectoryFromYaml"
        file_path="square_traj.yaml"
        output="{joint_trajectory_msg}"
      />
      <Action
        ID="GetRobotStateFromTrajectory"
        from_start="true"
        joint_state="{joint_state}"
        joint_trajectory_msg="{joint_trajectory_msg}"
        time_from_reference="0.000000"
      />
      <SubTree
        ID="Move to Joint State"
        _collapsed="true"
        joint_group_name="manipulator"
        target_joint_state="{joint_state}"
      />
      <Action ID="ExecuteTrajectory" />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Playback Square Trajectory">
      <MetadataFields>
        <Metadata runnable="true" />
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
