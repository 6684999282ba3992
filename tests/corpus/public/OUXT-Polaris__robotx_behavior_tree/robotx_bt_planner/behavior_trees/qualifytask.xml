<root main_tree_to_execute="BehaviorTree">
    <BehaviorTree ID="BehaviorTree">
        <Sequence>
            <Action ID="MoveGoalAction" goal_x="10.0" goal_y="5.0" goal_theta="0.0"/>
            <ForceSuccess>
                <Action ID="WaitAction" wait_time="5.0"/>
            </ForceSuccess>
            <Action ID="MoveGoalAction" goal_x="200.0" goal_y="5.0" goal_theta="0.0"/>
            <ForceSuccess>
                <Action ID="WaitAction" wait_time="5.0"/>
            </ForceSuccess>
        </Sequence>
    </BehaviorTree>
</root>
