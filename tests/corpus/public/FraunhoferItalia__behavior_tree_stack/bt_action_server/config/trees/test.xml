<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Test">
    <!-- ////////// -->
    <BehaviorTree ID="Test">
        <Sequence>
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
            <AlwaysSuccess />
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
            <AlwaysSuccess />
            <AlwaysSuccess />
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel />
    <!-- ////////// -->
</root>