<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>          
            <ForceSuccess>
                <KeepRunningUntilFailure>
                    <Inverter>
                 				<Delay delay_msec="2000">
                          <GetRobotPoseAction pose="{robot_pose}" />
                        </Delay>
                    </Inverter>
                </KeepRunningUntilFailure>
            </ForceSuccess>

            <RobotSeekInitAction game_file="robot_seek_upstairs1.json" />
    				<TrackAction mode="Track" rate="8" sound_track_mode="none" turn_base="0" />
            <KeepRunningUntilFailure>
                <ForceSuccess>
                    <Sequence>
                        <ObjectTrackerStatusAction ck_state="1" min_duration="1" position="tracked_position" />
                        <Fallback>
                          <Sequence>
                            <RobotSeekInBoundsCheckAction position="{tracked_position}"/>
                            <TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone1.wav"/>
                          </Sequence>
                          <Sequence>
                            <TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone2.wav"/>
                          </Sequence>                            
                        </Fallback>                          
                    </Sequence>
                </ForceSuccess>
            </KeepRunningUntilFailure>
        </Sequence>
    </BehaviorTree>
</root>
