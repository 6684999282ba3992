<root>
    <BehaviorTree>
        <Sequence>
            <ExampleAction/>
        </Sequence>
    </BehaviorTree>
</root>