<root main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <Action ID="MoveToGateAction" task_objects="{task_objects}"/>
        </Sequence>
    </BehaviorTree>
</root>