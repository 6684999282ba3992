<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<Repeat num_cycles="99999">
			<Sequence>
				<PoseDetectionControlAction enable="false" />

				<Delay delay_msec="4000">
					<TrackAction mode="Scan" rate="8" sound_track_mode="any" turn_base="false"/>
				</Delay>

				<SmileAction level="3" duration_ms="2000" />
				<HeadTiltAction angle="20" dwell_ms="500" />
			</Sequence>
		</Repeat>
	</BehaviorTree>
</root>
