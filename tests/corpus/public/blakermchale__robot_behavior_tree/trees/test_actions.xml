<root main_tree_to_execute="MainTree" BTCPP_format="4">
    <include path="square.xml"/>
    <BehaviorTree ID="MainTree">
        <Sequence name="test">
            <ArmTakeoff altitude="2.0"/>
            <SubTree ID="Square"/>
            <Land/>
        </Sequence>
    </BehaviorTree>
</root>