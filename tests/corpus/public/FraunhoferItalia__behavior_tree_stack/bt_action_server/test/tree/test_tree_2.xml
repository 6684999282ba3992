<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Action ID="PublishString" topic_name="test" message="Hello world!" />
            <Delay delay_msec="500">
                <Nonsense />
            </Delay>
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="TriggerService" />
    </TreeNodesModel>
    <!-- ////////// -->
</root>