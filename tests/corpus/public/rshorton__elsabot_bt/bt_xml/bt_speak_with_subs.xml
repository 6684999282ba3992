<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <KeepRunningUntilFailure>
              <Sequence>
                 <TextToSpeechActionClient msg1="Hello (player)" />
                 <TextToSpeechActionClient msg1="How are you?" />
              </Sequence>
        </KeepRunningUntilFailure>
    </BehaviorTree>
</root>
