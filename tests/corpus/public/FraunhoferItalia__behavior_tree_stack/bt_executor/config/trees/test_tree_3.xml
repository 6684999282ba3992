<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="TestTree3">
    <!-- ////////// -->
    <BehaviorTree ID="TestTree3">
        <Sequence>
            <AlwaysSuccess />
            <Delay delay_msec="500">
                <AlwaysSuccess />
            </Delay>
            <AlwaysFailure />
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel />
    <!-- ////////// -->
</root>