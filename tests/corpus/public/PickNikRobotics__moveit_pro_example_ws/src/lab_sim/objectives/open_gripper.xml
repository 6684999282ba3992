<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Open Gripper">
  <!--//////////-->
  <BehaviorTree
    ID="Open Gripper"
    _description="Open the gripper"
    _favorite="false"
  >
    <Decorator ID="ForceSuccess">
      <Action
        ID="MoveGripperAction"
        gripper_command_action_name="/robotiq_gripper_controller/gripper_cmd"
        position="0.05"
        timeout="15.000000"
      />
    </Decorator>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Open Gripper">
      <MetadataFields>
        <Metadata subcategory="Grasping" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
