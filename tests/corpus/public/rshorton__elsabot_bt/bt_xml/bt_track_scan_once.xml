<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<Sequence>
		  <PoseDetectionControlAction enable="false" />

      <TrackAction mode="Scan" rate="8" sound_track_mode="none" turn_base="true"/>
      <TextToSpeechActionClient msg1="Start" />
      <ScanWaitAction />
      <TextToSpeechActionClient msg1="End" />
      <TrackAction mode="Track" rate="8" sound_track_mode="none" turn_base="true" />

		</Sequence>

	</BehaviorTree>
</root>
