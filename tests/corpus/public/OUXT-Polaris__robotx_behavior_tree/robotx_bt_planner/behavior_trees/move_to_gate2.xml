<?xml version="1.0"?>
<root main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Action ID="MoveToGateAction" task_objects="{task_objects}"/>
            <Action ID="MoveGoalAction" goal_x="20.0" goal_y="5.0" goal_theta="0.0"/>
            <Action ID="MoveToGateAction" task_objects="{task_objects}"/>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="GetPoseFromBuoysAction">
            <inout_port name="pose"/>
            <inout_port name="task_objects"/>
        </Action>
        <Action ID="MoveAction">
            <inout_port name="pose"/>
        </Action>
        <Action ID="MoveToGateAction">
            <inout_port name="task_objects"/>
        </Action>
    </TreeNodesModel>
    <!-- ////////// -->
</root>

