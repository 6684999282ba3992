<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<KeepRunningUntilFailure>
			<ForceSuccess>
				<Sequence>
					<WakeWordDetectedAction since_sec="3.0" />
					<HeadTiltAction angle="10" dwell_ms="1500" />
					<TextToSpeechActionClient msg1="Hey there." />
				</Sequence>
			</ForceSuccess>
		</KeepRunningUntilFailure>
	</BehaviorTree>
</root>
