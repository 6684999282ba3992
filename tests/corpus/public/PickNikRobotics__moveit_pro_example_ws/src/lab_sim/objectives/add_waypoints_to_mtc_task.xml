<?xml version="1.0" encoding="utf-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Add Waypoints to MTC Task">
  <!--//////////-->
  <BehaviorTree
    ID="Add Waypoints to MTC Task"
    _description="Retrieves waypoints and adds them to an MTC task for motion planning."
    joint_group_name="manipulator"
    mtc_task="{mtc_task}"
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action
        ID="RetrieveWaypoint"
        waypoint_joint_state="{target_joint_state}"
        waypoint_name="Look at Table"
        joint_group_name="{joint_group_name}"
      />
      <Action
        ID="SetupMTCPlanToRobotState"
        joint_state="{target_joint_state}"
        name="SetupMTCPlanToRobotState"
        planning_group_name="{joint_group_name}"
        task="{mtc_task}"
      />
      <Action
        ID="RetrieveWaypoint"
        waypoint_joint_state="{target_joint_state}"
        waypoint_name="Workspace Right"
        joint_group_name="{joint_group_name}"
      />
      <Action
        ID="SetupMTCPlanToRobotState"
        joint_state="{target_joint_state}"
        name="SetupMTCPlanToRobotState"
        planning_group_name="{joint_group_name}"
        task="{mtc_task}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Add Waypoints to MTC Task">
      <inout_port name="joint_group_name" default="manipulator" />
      <inout_port name="mtc_task" default="{mtc_task}" />
      <MetadataFields>
        <Metadata subcategory="Motion - Task Planning" />
        <Metadata runnable="false" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
