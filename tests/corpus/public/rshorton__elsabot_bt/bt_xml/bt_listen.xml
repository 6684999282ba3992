<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Repeat num_cycles="3">
              <Sequence>
                 <SpeechToTextActionClient text="{said}" />
                 <TextToSpeechActionClient msg1="{said}"/>
                 <SpeechToTextActionClient text="{said}" />
                 <TextToSpeechActionClient msg1="{said}"/>
              </Sequence>
        </Repeat>
    </BehaviorTree>
</root>
