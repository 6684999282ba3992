<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Joint Diagnostic">
  <!--//////////-->
  <BehaviorTree
    ID="Joint Diagnostic"
    _description="Example of cycling through the min and max limits of a single joint, for hardware testing"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <!--Setup by moving home-->
      <SubTree
        ID="Move to Waypoint"
        waypoint_name="Look at Table"
        joint_group_name="manipulator"
        link_padding="0.0"
      />
      <Decorator ID="KeepRunningUntilFailure">
        <Control ID="Sequence">
          <!--If you use two waypoints that have identical joint values, except for one joint, you can use this Objective as a way to test a single joint repeatedly. This is useful for things like hardware diagnostics and hardware bringup.-->
          <SubTree
            ID="Move to Waypoint"
            waypoint_name="Wrist 2 Max"
            joint_group_name="manipulator"
            link_padding="0.0"
          />
          <SubTree
            ID="Move to Waypoint"
            waypoint_name="Wrist 2 Min"
            joint_group_name="manipulator"
            link_padding="0.0"
          />
        </Control>
      </Decorator>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Joint Diagnostic">
      <MetadataFields>
        <Metadata subcategory="Application - Basic Examples" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
