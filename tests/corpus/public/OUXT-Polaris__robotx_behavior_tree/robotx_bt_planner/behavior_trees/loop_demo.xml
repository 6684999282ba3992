<root main_tree_to_execute = "MainTree" >
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Action ID="MoveGoalAction" goal_x="10.0" goal_y="5.0" goal_theta="0.0"/>

            <Action ID="MoveGoalAction" goal_x="35.0" goal_y="10.0" goal_theta="0.0"/>

            <Action ID="MoveGoalAction" goal_x="45.0" goal_y="5.0" goal_theta="-1.57"/>

            <Action ID="MoveGoalAction" goal_x="10.0" goal_y="5.0" goal_theta="-3.1415"/>

            <Action ID="MoveGoalAction" goal_x="0.0" goal_y="-6.0" goal_theta="-3.1415"/>

            <Action ID="MoveGoalAction" goal_x="0.0" goal_y="5.0" goal_theta="1.57"/>
        </Sequence>
    </BehaviorTree>
</root>
