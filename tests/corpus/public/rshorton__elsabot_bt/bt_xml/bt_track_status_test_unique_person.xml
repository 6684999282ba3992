<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<Sequence>
			<TrackAction mode="TrackScan" rate="4" sound_track_mode="none" turn_base="true" unique_id="Scott" />
			<Repeat num_cycles="99999">
				<Sequence>
					<ForceSuccess>
						<Sequence>
							<ObjectTrackerStatusAction ck_state="1" min_duration="3" is_tracking="is_tracking" position="track_position"
								unique_id="track_unique_id" track_status="track_status"/>
							<!--TextToSpeechActionClient msg1="Detected" /-->
							<Inverter>
								<TextCompareAction text="{track_unique_id}" ck_for=""/>
							</Inverter>	
							<TextToSpeechActionClient msg1="" msg2="{track_unique_id}" />
						</Sequence>
					</ForceSuccess>

					<Sequence>
						<Delay delay_msec="3000">
							<SmileAction level="2" duration_ms="1000" />
						</Delay>
					</Sequence>

					<ForceSuccess>
						<Sequence>
							<ObjectTrackerStatusAction ck_state="0" min_duration="4" is_tracking="is_tracking" position="track_position"
								unique_id="track_unique_id" track_status="track_status"/>
							<TextToSpeechActionClient msg1="Not Detected" />
						</Sequence>
					</ForceSuccess>

					<Sequence>
						<Delay delay_msec="3000">
							<SmileAction level="2" duration_ms="1000" />
						</Delay>
					</Sequence>
				</Sequence>
			</Repeat>
		</Sequence>			
	</BehaviorTree>
</root>
