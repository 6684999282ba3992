<?xml version="1.0"?>
<root main_tree_to_execute="BehaviorTree">
    <!-- ////////// -->
    <BehaviorTree ID="BehaviorTree">
        <ReactiveSequence>
            <Fallback>
                <Inverter>
                    <Condition ID="IsObstacle" distance="1.0"/>
                </Inverter>
                <Sequence>
                    <Action ID="Back"/>
                    <Action ID="Turn"/>
                </Sequence>
            </Fallback>
            <Action ID="Forward"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="Back"/>
        <Action ID="Forward"/>
        <Condition ID="IsObstacle">
            <input_port default="1.0" name="distance">Distance to consider obstacle</input_port>
        </Condition>
        <Action ID="Turn"/>
    </TreeNodesModel>
    <!-- ////////// -->
</root>

