<root>
    <BehaviorTree ID="MainTree">
        <Sequence>
            <RetryUntilSuccessful num_attempts="-1">
                <MoveToPosition, target_position = {Align_Position}/>
                <TfListen, Position1 = {Align_Position}, timeout = 10/>
                <AliSp, need = Align_Position = {Align_Position}, Position3 = {Position3}/>
            </RetryUntilSuccessful>
        </Sequence>
    </BehaviorTree>
</root>