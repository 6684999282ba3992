<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<KeepRunningUntilFailure>
			<Sequence>
				<ForceSuccess>
					<Fallback>
						<Sequence>
							<ObjectDetectionAction class="cat" pose="detected_Pose" min_confidence="0.50" />
							<TextToSpeechActionClient msg1="meow" />
						</Sequence>
						<!--Sequence>
							<TextToSpeechActionClient msg1="Not Detected" />
						</Sequence-->
					</Fallback>
				</ForceSuccess>	
			</Sequence>
		</KeepRunningUntilFailure>
	</BehaviorTree>
</root>
