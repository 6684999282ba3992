<root BTCPP_format="4" main_tree_to_execute = "MainTree" >
    <BehaviorTree ID="MainTree">
       <Sequence name="root_sequence">
           <Recharge    name="recharge"/>
       </Sequence>
    </BehaviorTree>
</root>
