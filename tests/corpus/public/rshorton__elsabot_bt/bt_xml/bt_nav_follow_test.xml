<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
	      <TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="false"/>
	        <Repeat num_cycles="3">
	            <Sequence>
	                <SmileAction level="3" duration_ms="2000" />
	                <SetBlackboard output_key="Goal_a" value="0.0, 0.0, 0.0" />
	                <Sequence>
	                	<ForceSuccess>
	                    	<Nav2NavigateAction goal="{Goal_a}" behavior_tree="/home/elsabot/robot_ws/src/elsabot_4wd/nav_bt/follow_point.xml" />
                   		</ForceSuccess>
	               </Sequence>
	            </Sequence>
	        </Repeat>
        </Sequence>
    </BehaviorTree>
</root>
