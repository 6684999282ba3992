<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Delay delay_msec="1000">
                <AlwaysSuccess/>
            </Delay>
            <AlwaysSuccess/>
            <AlwaysSuccess/>
            <Delay delay_msec="2000">
                <AlwaysSuccess/>
            </Delay>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel/>
    <!-- ////////// -->
</root>
