<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="AddCollisionObjectToPlanningScene">
  <!--//////////-->
  <BehaviorTree
    ID="AddCollisionObjectToPlanningScene"
    _description="Adds a prebuilt CollisionObject to the planning scene and verifies that it is present."
    _favorite="false"
  >
    <Control ID="Sequence">
      <Action
        ID="AddCollisionObject"
        collision_object="{collision_object}"
        overwrite="true"
      />
      <Action
        ID="GetCurrentPlanningScene"
        planning_scene_msg="{planning_scene}"
      />
      <Action
        ID="IsCollisionObjectInPlanningScene"
        planning_scene="{planning_scene}"
        collision_object_name="{object_id}"
      />
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="AddCollisionObjectToPlanningScene">
      <MetadataFields>
        <Metadata runnable="false" />
        <Metadata subcategory="Perception - Planning Scene" />
      </MetadataFields>
      <inout_port name="collision_object" default="{collision_object}" />
      <inout_port name="object_id" default="" type="std::string">
        ID used to verify the object was added; must match the id field of the
        wired collision_object.
      </inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
