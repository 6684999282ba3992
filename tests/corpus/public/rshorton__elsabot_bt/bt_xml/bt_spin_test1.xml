<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Repeat num_cycles="1">
            <Sequence>
                <RobotSpin angle="180" velocity="0.5"/>
                <RobotSpin angle="-180" velocity="0.5"/>
                <RobotSpin angle="-90" velocity="0.5"/>
                <RobotSpin angle="90" velocity="0.5"/>
                <RobotSpin angle="360" velocity="0.5"/>
            </Sequence>
        </Repeat>
    </BehaviorTree>
</root>
