<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<KeepRunningUntilFailure>
			<Sequence>
				<ForceSuccess>
					<Fallback>
						<Sequence>
							<ObjectDetectionAction class="person" pose="detected_Pose" min_confidence="0.85" />
							<TextToSpeechActionClient msg1="Detected" />
						</Sequence>
						<Sequence>
							<TextToSpeechActionClient msg1="Not Detected" />
						</Sequence>
					</Fallback>
				</ForceSuccess>	
			</Sequence>
		</KeepRunningUntilFailure>
	</BehaviorTree>
</root>
