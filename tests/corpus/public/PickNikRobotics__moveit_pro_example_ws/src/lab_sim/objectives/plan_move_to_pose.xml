<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Plan Move To Pose">
  <!--//////////-->
  <BehaviorTree
    ID="Plan Move To Pose"
    _description="Plan an MTC task, but do not execute it"
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action
        ID="InitializeMTCTask"
        task_id="move_to_pose"
        task="{move_to_pose_task}"
      />
      <Action ID="SetupMTCCurrentState" task="{move_to_pose_task}" />
      <Action
        ID="SetupMTCPlanToPose"
        ik_frame="grasp_link"
        planning_group_name="manipulator"
        target_pose="{target_pose}"
        task="{move_to_pose_task}"
      />
      <Action
        ID="PlanMTCTask"
        solution="{move_to_pose_solution}"
        task="{move_to_pose_task}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Plan Move To Pose">
      <inout_port name="target_pose" default="{target_pose}" />
      <inout_port
        name="move_to_pose_solution"
        default="{move_to_pose_solution}"
      />
      <MetadataFields>
        <Metadata subcategory="Motion - Planning" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
