<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
        <Repeat num_cycles="1">
            <Fallback name="get_answer">
              <Sequence>
                 <TextToSpeechActionClient msg1="Hi there" />
                 <Delay delay_msec="500">
                   <SmileAction level="3" duration_ms="2000"/>
                 </Delay>
                 <Delay delay_msec="2000">
                   <TextToSpeechActionClient msg1="What's your name?" />
                 </Delay>
                 <SpeechToTextActionClient text="{said}" />
                 <TextToSpeechActionClient msg1="You said" />
                 <TextToSpeechActionClient msg1="{said}" />
              </Sequence>
              <ForceFailure>
                <HeadTiltAction angle="45" dwell_ms="1500" />
              </ForceFailure>
              <TextToSpeechActionClient msg1="I'm sorry, but I didn't you" />
            </Fallback>
        </Repeat>
        <TextToSpeechActionClient msg1="Goodbye" />
        </Sequence>
    </BehaviorTree>
</root>
