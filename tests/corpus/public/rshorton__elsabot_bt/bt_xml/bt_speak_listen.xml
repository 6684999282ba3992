<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <Repeat num_cycles="99">
            <Fallback name="get_answer">
                <Sequence>
                    <Delay delay_msec="3000">
                        <Action ID="TextToSpeechActionClient" msg1="What's your name?"/>
                    </Delay>
                    <Action ID="SpeechToTextActionClient" text="{said}"/>
                    <Action ID="TextToSpeechActionClient" msg1="You said"/>
                    <Action ID="TextToSpeechActionClient" msg1="{said}"/>
                </Sequence>
                <Action ID="TextToSpeechActionClient" msg1="I'm sorry, but I didn't hear a response"/>
            </Fallback>
        </Repeat>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="SpeechToTextActionClient">
            <output_port name="text" type="std::string"/>
        </Action>
        <Action ID="TextToSpeechActionClient">
            <input_port name="msg" type="std::string"/>
        </Action>
    </TreeNodesModel>
    <!-- ////////// -->
</root>

