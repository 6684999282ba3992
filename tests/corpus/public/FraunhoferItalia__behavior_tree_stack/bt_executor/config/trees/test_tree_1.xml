<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="TestTree1">
    <!-- ////////// -->
    <BehaviorTree ID="TestTree1">
        <Sequence>
            <Delay delay_msec="6000">
                <AlwaysSuccess />
            </Delay>
            <AlwaysSuccess />
            <AlwaysSuccess />
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel />
    <!-- ////////// -->
</root>