<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
        <Sequence>
            <SetBlackboard output_key="pose_set" value="0" />
            <SetBlackboard output_key="said_pose_waiting" value="0" />

            <KeepRunningUntilFailure>
                <ReactiveSequence>
                    <ForceSuccess>
                        <Sequence>
                            <WakeWordDetectedAction since_sec="3.0" />
                            <SpeechToTextActionClient text="{said}" />
                            <Fallback>
                                <Sequence>
                                    <TextCompareAction text="{said}" ck_for=".*(stop).*" />
                                    <SetBlackboard output_key="go" value="0" />
                                </Sequence>                                    
                                <Sequence>
                                    <TextCompareAction text="{said}" ck_for=".*(go|lap).*" />
                                    <SetBlackboard output_key="go" value="1" />
                                </Sequence>                                    
                            </Fallback>
                        </Sequence>
                    </ForceSuccess>                        
                    <Fallback>
                        <BlackboardCheckInt value_A="{pose_set}" value_B="1" return_on_mismatch="FAILURE">
                            <ForceSuccess>
                                <Fallback>
                                    <BlackboardCheckInt value_A="{go}" value_B="1" return_on_mismatch="FAILURE" >
                                        <Sequence>
                                            <Repeat num_cycles="1">
                                                <Sequence>
                                                    <SetBlackboard output_key="end_pos" value="0.0,0.0,0.0" />
                                                    <SetBlackboard output_key="intermediate_pos" value="3.14,-0.36,0.0" />
                                                    <TextToSpeechActionClient msg1="Here we go." />
                                                    <SetBlackboard output_key="moving" value="1" />
                                                    <ReactiveSequence>
                                                        <Nav2NavigateActionLoop loop_end_pos="{end_pos}" loop_intermediate_pos="{intermediate_pos}"/>
                                                        <TextToSpeechActionClient msg1="That was fun." />    
                                                        <SetBlackboard output_key="go" value="0" />
                                                        <SetBlackboard output_key="moving" value="0" />
                                                    </ReactiveSequence>                                            
                                                </Sequence>
                                            </Repeat>
                                        </Sequence>
                                    </BlackboardCheckInt>
                                    <Sequence>
                                        <BlackboardCheckInt value_A="{moving}" value_B="1" return_on_mismatch="FAILURE">
                                            <Sequence>
                                                <SetBlackboard output_key="moving" value="0" />
                                                <SetBlackboard output_key="go" value="0" />
                                            </Sequence>                                                
                                        </BlackboardCheckInt>
                                    </Sequence>
                                </Fallback>                                    
                            </ForceSuccess>                            
                        </BlackboardCheckInt>
                        <Sequence>
                            <Fallback>
                                <Sequence>
                                    <GetRobotPoseAction pose="{robot_pose}" />
                                    <SetBlackboard output_key="pose_set" value="1" />
                                    <TextToSpeechActionClient msg1="I know my position now.  Just say 'elsabot go', for a lap around the yard." />    
                                </Sequence>                            
                                <Fallback>
                                    <BlackboardCheckInt value_A="{said_pose_waiting}" value_B="0" return_on_mismatch="FAILURE">
                                        <Sequence>
                                            <TextToSpeechActionClient msg1="Hold on, I'm waiting for my position to be set." />
                                            <SetBlackboard output_key="said_pose_waiting" value="1" />
                                        </Sequence>
                                    </BlackboardCheckInt>                                        
                                    <Sequence>
                                        <Delay delay_msec="5000">
                                            <SetBlackboard output_key="dummy" value="0" />
                                        </Delay>
                                    </Sequence>
                                </Fallback>    
                            </Fallback>
                        </Sequence>
                    </Fallback>
                </ReactiveSequence>                    
            </KeepRunningUntilFailure>            
        </Sequence>            
    </BehaviorTree>
</root>
