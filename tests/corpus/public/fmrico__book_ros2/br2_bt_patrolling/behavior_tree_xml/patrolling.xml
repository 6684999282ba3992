<?xml version="1.0"?>
<root main_tree_to_execute="BehaviorTree">
    <!-- ////////// -->
    <BehaviorTree ID="BehaviorTree">
        <KeepRunningUntilFailure>
            <ReactiveSequence>
                <Fallback>
                    <Action ID="BatteryChecker"/>
                    <Sequence>
                        <Action ID="GetWaypoint" waypoint="{recharge_wp}" wp_id="recharge"/>
                        <Action ID="Move" goal="{recharge_wp}"/>
                        <Action ID="Recharge"/>
                    </Sequence>
                </Fallback>
                <Sequence>
                    <Action ID="GetWaypoint" waypoint="{wp}" wp_id="next"/>
                        <Parallel success_threshold="1" failure_threshold="1">
                          <Action ID="TrackObjects"/>
                          <Action ID="Move" goal="{wp}"/>
                        </Parallel>
                    <Action ID="Patrol"/>
                </Sequence>
            </ReactiveSequence>
        </KeepRunningUntilFailure>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="BatteryChecker"/>
        <Action ID="GetWaypoint">
            <output_port name="waypoint"/>
            <input_port name="wp_id"/>
        </Action>
        <Action ID="Move">
            <input_port name="goal"/>
        </Action>
        <Action ID="Patrol"/>
        <Action ID="Recharge"/>
        <Action ID="TrackObjects"/>
    </TreeNodesModel>
    <!-- ////////// -->
</root>

