<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<Sequence>
			<Repeat num_cycles="999">
			<Fallback>
				<Sequence>
					<Delay delay_msec="3000">
	          		<TextToSpeechActionClient msg1="Say something" />
					</Delay>
	          		<TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone1.wav"/>
					<SpeechToTextActionClient text="{said}" />
	          		<TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone2.wav"/>
					<TextToSpeechActionClient msg1="You said" />
					<TextToSpeechActionClient msg1="{said}" />
				</Sequence>

				<TextToSpeechActionClient msg1="I'm sorry, but I didn't here you" />
			</Fallback>
			</Repeat>
			<TextToSpeechActionClient msg1="Goodbye" />
		</Sequence>
	</BehaviorTree>
</root>
