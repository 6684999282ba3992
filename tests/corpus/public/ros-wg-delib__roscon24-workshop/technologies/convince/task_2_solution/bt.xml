<root BTCPP_format="4">
    <BehaviorTree>
        <ReactiveSequence>
            <Condition ID="TopicCondition" name="alarm" />
            <Action ID="TopicAction" name="charge" />
        </ReactiveSequence>
    </BehaviorTree>
</root>
