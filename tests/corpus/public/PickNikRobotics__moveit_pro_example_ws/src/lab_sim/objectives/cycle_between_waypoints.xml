<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Cycle Between Waypoints">
  <BehaviorTree
    ID="Cycle Between Waypoints"
    _description="Example of repeatedly moving between two saved poses."
    _favorite="false"
  >
    <Decorator ID="KeepRunningUntilFailure">
      <Control ID="Sequence">
        <SubTree
          ID="Move to Waypoint"
          waypoint_name="Above Pick Object"
          joint_group_name="manipulator"
        />
        <SubTree
          ID="Move to Waypoint"
          waypoint_name="Look at Table"
          joint_group_name="manipulator"
        />
      </Control>
    </Decorator>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Cycle Between Waypoints">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
