<root BTCPP_format="4" main_tree_to_execute = "MainTree" >
    <BehaviorTree ID="MainTree">
       <Sequence name="root_sequence">
           <Move           name="move" goal="${arg2}"  goal_reached="${goal_reached}"/>
           <OpenGripper    name="open_gripper"/>
           <CloseGripper   name="close_gripper"/>
       </Sequence>
    </BehaviorTree>
</root>
