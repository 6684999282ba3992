<?xml version="1.0"?>
<root BTCPP_format="4"  main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Delay delay_msec="1000">
                <AlwaysSuccess/>
            </Delay>
            <Action ID="PublishString" topic_name="test" message="Hello world!"/>
            <AlwaysSuccess/>
            <Action ID="PublishString" topic_name="test" message="Hello world2!"/>
            <AlwaysSuccess/>
        </Sequence>
    </BehaviorTree>
</root>

