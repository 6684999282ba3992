<root BTCPP_format="4" main_tree_to_execute="MainTree">

	<BehaviorTree ID="Init">
		<Sequence>
			<SetBlackboard output_key="exit_key" value="0" />
			<SetBlackboard output_key="stop_key" value="0" />
			<SetBlackboard output_key="do_greeting" value="0" />
			<SetBlackboard output_key="do_menu" value="0" />
			<SetBlackboard output_key="person_detected" value="0" />
		</Sequence>
	</BehaviorTree>

	<BehaviorTree ID="Terminate">
		<Sequence>
			<TextToSpeechActionClient msg1="Goodbye (player)" />
		</Sequence>
	</BehaviorTree>

	<BehaviorTree ID="Greet">
		<Sequence>
			<TextToSpeechActionClient msg1="Hi there (player)" />
			<Delay delay_msec="500">
				<SmileAction level="3" duration_ms="2000" />
			</Delay>
			<Delay delay_msec="1000">
				<SmileAction level="0" duration_ms="1" />
			</Delay>
		</Sequence>
	</BehaviorTree>

  <!--  Robot Find numbers/shapes game -->
	<BehaviorTree ID="RobotFind">
		<Sequence>
			<PoseDetectionControlAction enable="true" />
			<AntennaAction rate="5" intensity="10" left_blink_pattern="1100" right_blink_pattern="0011" />
      		<!-- Only use head tracking -->
			<TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="0" />
			<!-- Set challenging mode which just randomly orders the numbers/shapes -->
			<SetBlackboard output_key="challenging" value="1" />

			<!-- Or Prompt for challenging mode -->
			<!--
			<TextToSpeechActionClient msg1="Do you want to play the more challenging version?" />
			<SpeechToTextActionClient text="{said}" />
			<ForceSuccess>
				<Sequence>
				<TextCompareAction text="{said}" ck_for=".*(yes|yeah|okay|ok|sure).*" />
				<TextToSpeechActionClient msg1="Ok, we will play the challenging version." />
				<SetBlackboard output_key="challenging" value="1" />
				</Sequence>
			</ForceSuccess>
			-->

			<!-- Spin a bit to get better localized in the case the initial pose was just set -->
			<TextToSpeechActionClient
				msg1="Hold on while I check my location." />
			<RobotSpin angle="-180" velocity="0.4" />
			<RobotSpin angle="180" velocity="0.4" />

      		<!-- Read the json setup for this game -->
			<RobotFindInitAction game_file="robot_find.json" object_type="shapes" random_order="{challenging}"
				needs_init="{needs_init}" robot_pose="{robot_pose}" />

			<!-- Prompt for game setup if already setup -->
			<!-- <ForceSuccess> <Sequence> <BlackboardCheckInt value_A="{needs_init}" value_B="0" return_on_mismatch="FAILURE">
				<Sequence> <TextToSpeechActionClient msg1="Do you want to setup the game?" /> <SpeechToTextActionClient text="{said}" /> <TextCompareAction
				text="{said}" ck_for=".*(yes|yeah|okay|ok|sure).*" /> <SetBlackboard output_key="needs_init" value="1" /> </Sequence>
				</BlackboardCheckInt> </Sequence> </ForceSuccess> -->

			<Fallback>
				<!-- Perform initialization of the number locations if not already specified. After this finishes you will need to start
					the game again, and it will use the initialized game values. -->
				<BlackboardCheckInt value_A="{needs_init}" value_B="1" return_on_mismatch="FAILURE">
					<Sequence>
						<TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="1" />
						<TextToSpeechActionClient
							msg1="Game setup. I will ask you to stand at each of the locations.  Put both hands on your hips when you arrive at each location to continue." />
						<ForceSuccess>
							<Sequence>
								<TextToSpeechActionClient
									msg1="Please send in the middle of the game. After the robot aligns to you, put both hands on your hips." />
								<RetryUntilSuccessful num_attempts="20">
									<Delay delay_msec="2000">
										<HumanPoseDetect expected_pose_left="OnHip" expected_pose_right="OnHip" pose_lr_check="both"
											detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
											pose_right_speech="{pose_right_speech}" />
									</Delay>
								</RetryUntilSuccessful>
								<TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="0" />
							</Sequence>
						</ForceSuccess>

						<ForceSuccess>
							<KeepRunningUntilFailure>
								<Sequence>
									<RobotFindNextStepAction item_name="{item_name}" />
									<TextToSpeechActionClient msg1="Please stand on " msg2="{item_name}" />
									<RetryUntilSuccessful num_attempts="20">
										<Delay delay_msec="2000">
											<Sequence>
												<HumanPoseDetect expected_pose_left="OnHip" expected_pose_right="OnHip" pose_lr_check="both"
													detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
													pose_right_speech="{pose_right_speech}" />
												<ObjectTrackerLocationStatusAction x="{x}" y="{y}" />
												<RobotFindSetPositionAction x="{x}" y="{y}" />
											</Sequence>
										</Delay>
									</RetryUntilSuccessful>
								</Sequence>
							</KeepRunningUntilFailure>
						</ForceSuccess>
						<TextToSpeechActionClient msg1="Finished setting up" />
						<TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="0" />
					</Sequence>
				</BlackboardCheckInt>

        		<!-- Main game sequence -->
				<Sequence>
				  	<!-- Move the saved location that faces the playing field -->
          			<Nav2NavigateAction goal="{robot_pose}" />
					<TextToSpeechActionClient msg1="I'm ready, let's play!" />

					<ForceSuccess>
						<KeepRunningUntilFailure>
							<Sequence>
							  <!-- Get the next item to ask to stand on, prompt for that, and then keep checking for
							       the player to be close enough. Repeat for each item. -->
								<RobotFindNextStepAction item_name="{item_name}" />
								<TextToSpeechActionClient msg1="Please stand on the " msg2="{item_name}" />
								<RetryUntilSuccessful num_attempts="200">
									<Delay delay_msec="1000">
										<Sequence>
											<ObjectTrackerLocationStatusAction x="{x}" y="{y}" />
											<RobotFindCheckStepAction x="{x}" y="{y}" />
											<AntennaAction rate="0" intensity="10" left_blink_pattern="10" right_blink_pattern="01" />
											<GetRandomSelectionAction
												options="Fabulous!|Good!|Nice!|Cool!|Super!|Great!|That's Great|Wonderful!|Fantastic!|Nice going!|Groovy baby|Splendid"
												selected="{to_say}" />
											<TextToSpeechActionClient msg1="{to_say}" />
											<AntennaAction rate="5" intensity="10" left_blink_pattern="1100" right_blink_pattern="0011" />
										</Sequence>
									</Delay>
								</RetryUntilSuccessful>
							</Sequence>
						</KeepRunningUntilFailure>
					</ForceSuccess>
					<TextToSpeechActionClient msg1="Great Job! You finished the game!" />
					<SmileAction level="3" duration_ms="2000" />
					<Delay delay_msec="2500">
						<SetBlackboard output_key="dummy" value="0" />
					</Delay>
				</Sequence>
			</Fallback>
		</Sequence>
	</BehaviorTree>

  	<!-- Robot Say game -->
	<BehaviorTree ID="RobotSays">
		<Sequence>
			<TextToSpeechActionClient
				msg1="Here's how to play robot says. I'll tell you where to put your hands and arms and then you try to do that. If you want to stop, just say hey Elsa bot." />
			<Delay delay_msec="3000">
				<SetBlackboard output_key="break" value="0" />
			</Delay>
			<SetBlackboard output_key="say_fun_msg" value="0" />
			<RobotSaysInitAction easy="1" level_start="0" level_end="3" />
			<ForceSuccess>
				<KeepRunningUntilFailure>
					<BlackboardCheckInt value_A="{break}" value_B="0" return_on_mismatch="FAILURE">
						<Fallback>

							<!-- Main Game sequence -->
							<Sequence>
								<Fallback>
									<!-- Get the next pose, blink the antenna LED corresponding to l/r and speak the pose request -->
									<Sequence>
										<RobotSaysNextStepAction pose_name_l="{pose_name_l}" pose_name_r="{pose_name_r}"
											pose_lr_check="{pose_lr_check}" pose_speech="{pose_speech}" step_index="{step_index}" />

										<ForceSuccess>
											<Sequence>
												<TextCompareAction text="{pose_lr_check}" ck_for="left" />
												<AntennaAction rate="5" intensity="10" left_blink_pattern="110" right_blink_pattern="00" />
											</Sequence>
										</ForceSuccess>
										<ForceSuccess>
											<Sequence>
												<TextCompareAction text="{pose_lr_check}" ck_for="right" />
												<AntennaAction rate="5" intensity="10" left_blink_pattern="000" right_blink_pattern="110" />
											</Sequence>
										</ForceSuccess>
										<ForceSuccess>
											<Sequence>
												<TextCompareAction text="{pose_lr_check}" ck_for="any" />
												<AntennaAction rate="5" intensity="10" left_blink_pattern="1100" right_blink_pattern="0011" />
											</Sequence>
										</ForceSuccess>

										<TextToSpeechActionClient msg1="{pose_speech}" />
										<SetBlackboard output_key="pose_detected" value="0" />

                    					<!-- Give the player time to make the pose. -->
										<Timeout msec="60000">
											<RetryUntilSuccessful num_attempts="60">
												<Sequence>
													<Delay delay_msec="2000">
														<SetBlackboard output_key="dummy" value="0" />
													</Delay>

													<!-- Check for the pose and react accordingly -->
													<Fallback>
														<!-- Check for wake word and if detected speak the game menu and get the response -->
														<Sequence>
															<SetBlackboard output_key="dummy" value="0" />
															<WakeWordDetectedAction since_sec="3.0" />
															<HeadTiltAction angle="10" dwell_ms="1500" />
															<TextToSpeechActionClient
																msg1="Hey there. Say stop to end, say continue to keep playing, say next to go to the next pose. To change the level say level easy, level left, level right, level challenging, or level all." />
															<SpeechToTextActionClient text="{said}" />
															<Fallback>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*stop.*" />
																	<TextToSpeechActionClient msg1="Ok, let's stop playing this game." />
																	<SetBlackboard output_key="break" value="1" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*easy.*" />
																	<TextToSpeechActionClient msg1="Ok, let's play the easy level." />
																	<RobotSaysInitAction level_start="0" level_end="0" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*left.*" />
																	<TextToSpeechActionClient msg1="Ok, let's play the left-hand level." />
																	<RobotSaysInitAction level_start="1" level_end="1" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*right.*" />
																	<TextToSpeechActionClient msg1="Ok, let's play the right-hand level." />
																	<RobotSaysInitAction level_start="2" level_end="2" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*chal.*" />
																	<TextToSpeechActionClient msg1="Ok, let's play the most challenging level." />
																	<RobotSaysInitAction level_start="3" level_end="3" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*all.*" />
																	<TextToSpeechActionClient msg1="Ok, let's play all levels." />
																	<RobotSaysInitAction level_start="0" level_end="3" />
																</Sequence>
																<Sequence>
																	<TextCompareAction text="{said}" ck_for=".*next.*" />
																	<TextToSpeechActionClient msg1="Ok, let's continue with the next pose." />
																</Sequence>
															</Fallback>
														</Sequence>

														<!-- If pose detected, then voice praise and blink the LEDs excitedly -->
														<Sequence>
															<HumanPoseDetect expected_pose_left="{pose_name_l}" expected_pose_right="{pose_name_r}"
																pose_lr_check="{pose_lr_check}" detected_person="{detected_person}"
																pose_left_speech="{pose_left_speech}" pose_right_speech="{pose_right_speech}" />
															<AntennaAction rate="0" intensity="10" left_blink_pattern="10" right_blink_pattern="01" />
															<GetRandomSelectionAction
																options="Fabulous!|Good!|Nice!|Cool!|Super!|Great!|That's Great|Wonderful!|Fantastic!|Nice going!|Groovy baby|Splendid"
																selected="{to_say}" />
															<TextToSpeechActionClient msg1="{to_say}" />
															<SetBlackboard output_key="pose_detected" value="1" />
														</Sequence>

														<!-- Check for a person still in view. Quit game if the player leaves. -->
														<Sequence>
															<TextCompareAction text="{detected_person}" ck_for="no" />
															<HeadTiltAction angle="20" dwell_ms="1500" />
															<AntennaAction rate="5" intensity="10" left_blink_pattern="11110"
																right_blink_pattern="11110" />
															<TextToSpeechActionClient
																msg1="Hey there! Where did you go?  I'll wait a while for you to come back." />
															<Fallback>
																<RetryUntilSuccessful num_attempts="10">
																	<Sequence>
																		<Delay delay_msec="3000">
																			<SetBlackboard output_key="dummy" value="0" />
																		</Delay>
																		<HumanPoseDetect expected_pose_left="{pose_name_l}"
																			expected_pose_right="{pose_name_r}" pose_lr_check="presence" detected_person="{detected_person}"
																			pose_left_speech="{pose_left_speech}" pose_right_speech="{pose_right_speech}" />
																		<TextToSpeechActionClient msg1="Great, you're back.  Let's keep playing!" />
																	</Sequence>
																</RetryUntilSuccessful>
																<Sequence>
																	<TextCompareAction text="{detected_person}" ck_for="no" />
																	<SetBlackboard output_key="break" value="1" />
																	<SetBlackboard output_key="stop_key" value="1" />
																	<TextToSpeechActionClient
																		msg1="Oh well...maybe you will come back later.  Stopping game." />
																</Sequence>
															</Fallback>
														</Sequence>

														<!-- Check for both hands above head which means to skip this pose -->
														<Sequence>
															<HumanPoseDetect expected_pose_left="Abovehead" expected_pose_right="Abovehead"
																pose_lr_check="both" detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
																pose_right_speech="{pose_right_speech}" />
															<TextToSpeechActionClient msg1="Ok, let's continue with the next pose" />
														</Sequence>

													</Fallback>
												</Sequence>
											</RetryUntilSuccessful>
										</Timeout>

										<ForceSuccess>
											<BlackboardCheckInt value_A="{pose_detected}" value_B="0" return_on_mismatch="FAILURE">
												<Sequence>
													<AntennaAction rate="0" intensity="10" left_blink_pattern="0" right_blink_pattern="0" />
												</Sequence>
											</BlackboardCheckInt>
										</ForceSuccess>

										<!-- Say a friendly "I'm having fun message" at most once per round -->
										<ForceSuccess>
										  	<Sequence>
											  	<!-- Enable after 4th step -->
												<ForceSuccess>
													<BlackboardCheckInt value_A="{step_index}" value_B="3" return_on_mismatch="FAILURE">
													<SetBlackboard output_key="say_fun_msg" value="1" />
													</BlackboardCheckInt>
												</ForceSuccess>

												<BlackboardCheckInt value_A="{say_fun_msg}" value_B="1" return_on_mismatch="FAILURE">
													<Sequence>
														<GetRandomSelectionAction
															options="I'm having fun playing with you (player)! I hope you're having fun too.|You're doing great!|nothing|nothing"
															selected="{to_say}" />
														<Delay delay_msec="2000">
															<SetBlackboard output_key="dummy" value="0" />
														</Delay>
														<ForceSuccess>
															<Sequence>
																<Inverter>
																	<TextCompareAction text="{to_say}" ck_for="nothing" />
																</Inverter>
																<Delay delay_msec="1500">
																	<HeadTiltAction angle="20" dwell_ms="1500" />
																</Delay>
																<TextToSpeechActionClient msg1="{to_say}" />
																<Delay delay_msec="1000">
																	<SetBlackboard output_key="say_fun_msg" value="0" />
																</Delay>
															</Sequence>
														</ForceSuccess>
													</Sequence>
												</BlackboardCheckInt>
                      						</Sequence>
										</ForceSuccess>

									</Sequence>

									<!-- This fallback is run if no more poses left for the current game round. In that case, try to get the next round
										if more left. If no more, voice the end-of-game message and exit game. -->
									<Fallback>
										<Sequence>
											<AntennaAction rate="5" intensity="10" left_blink_pattern="1100" right_blink_pattern="0011" />
											<RobotSaysNextPassAction level_desc="{level_desc}" />
											<TextToSpeechActionClient msg1="Let's play the next level, " msg2="{level_desc}" />
											<SmileAction level="3" duration_ms="2000" />
											<Delay delay_msec="2500">
												<SetBlackboard output_key="dummy" value="0" />
											</Delay>
										</Sequence>

										<!-- No more game passes, end of game. -->
										<ForceFailure>
											<Sequence>
												<TextToSpeechActionClient msg1="You finished playing the game. Great job (player)!" />
												<SmileAction level="3" duration_ms="2000" />
												<Delay delay_msec="2500">
													<SetBlackboard output_key="dummy" value="0" />
												</Delay>
											</Sequence>
										</ForceFailure>
									</Fallback>

								</Fallback>
							</Sequence>
						</Fallback>
					</BlackboardCheckInt>
				</KeepRunningUntilFailure>
			</ForceSuccess>
		</Sequence>
	</BehaviorTree>

  <!--  Robot Hide and Seek game -->
	<BehaviorTree ID="RobotSeek">
		<KeepRunningUntilFailure>
			<Sequence>
				<!--TextToSpeechActionClient msg1="Hold on while I get ready. " /-->
				<PoseDetectionControlAction enable="1" />
				<Nav2ClearGlobalCostMap />
				<!-- Load the search positions from the config json file.  This will calculate a path
				     to each location and determine the closet one to try first. -->
				<!--RobotSeekInitAction game_file="robot_seek_backyard1.json" /-->
				<RobotSeekInitAction game_file="robot_seek_upstairs1.json" />
				<TrackAction mode="None" rate="2" sound_track_mode="none" turn_base="0" />
				<!--TextToSpeechActionClient msg1="Let's play!" /-->
				<TextToSpeechActionClient msg1="I'll count to 10 while you go and hide." />
				<!-- Turn around and count to 10 -->
				<RobotSpin angle="180" velocity="1.8" />
				<TrackAction mode="LookDown" rate="2" sound_track_mode="none" turn_base="0" />
				<AntennaAction rate="5" intensity="10" left_blink_pattern="10" right_blink_pattern="10" />
				<TextToSpeechActionClient msg1="1,2,3,4,5,6,7,8,9,10! Ready or not here I come!" />
				<AntennaAction rate="5" intensity="10" left_blink_pattern="10" right_blink_pattern="01" />
				<TrackAction mode="Scan" rate="6" sound_track_mode="none" turn_base="0" />
				<RobotSpin angle="-180" velocity="1.8" />
				<SetBlackboard output_key="found" value="0" />
				<ForceSuccess>
					<Fallback>
					  <!-- Go to each search location.  Search while moving and at the position -->
						<KeepRunningUntilFailure>
							<ReactiveSequence>
								<Fallback>
									<Inverter>
									  <!-- Both object detection and pose detection are used for best detection results.  -->
									  	<Sequence>
											<!--Fallback ID="Detection" -->
												<!--ObjectDetectionAction class="person" pose="detected_Pose" min_confidence="0.85" /-->
												<!--HumanPoseDetect pose_lr_check="presence" min_points="12" expected_pose_left=""
													expected_pose_right="" detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
													pose_right_speech="{pose_right_speech}" /-->
											<!--/Fallback-->
											<ObjectTrackerStatusAction ck_state="1" min_duration="0.1" position="tracked_position" />
											<Fallback>
												<RobotSeekInBoundsCheckAction position="{tracked_position}"/>
												<!--ForceFailure>
					                            	<TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone2.wav"/>
												</ForceFailure -->
											</Fallback>	
										</Sequence>
									</Inverter>
									<ForceFailure>
										<SetBlackboard output_key="found" value="1" />
									</ForceFailure>
								</Fallback>
								<Sequence>
									<RobotSeekNextSearchPose next_goal="{next_goal}" goal_speech="{goal_speech}"
										spin_at_goal="{spin_at_goal}" scan_at_goal="{scan_at_goal}" />
									<TrackAction mode="Scan" rate="8" sound_track_mode="none" turn_base="0" />
									<SubTree ID="MoveRobot" target="next_goal" />
									<!-- TextToSpeechActionClient msg1="{goal_speech}" / -->
									<TextToSpeechActionClient msg1="Are you over here?" />

									<!-- The config for each location specifies whether to turn around to search
									     or just move the head back and forth -->
									<BlackboardCheckInt value_A="{spin_at_goal}" value_B="1" return_on_mismatch="SUCCESS">
										<Sequence>
											<TrackAction mode="Scan" rate="8" sound_track_mode="none" turn_base="0" />
											<RobotSpin angle="359" velocity="1.0" />
										</Sequence>
									</BlackboardCheckInt>
									<BlackboardCheckInt value_A="{scan_at_goal}" value_B="1" return_on_mismatch="SUCCESS">
										<Sequence>
											<TrackAction mode="Scan" rate="8" sound_track_mode="none" turn_base="0" />
											<ScanWaitAction />
										</Sequence>
									</BlackboardCheckInt>
									<TextToSpeechActionClient msg1="I'm still looking for you." />
								</Sequence>
							</ReactiveSequence>
						</KeepRunningUntilFailure>
						<Sequence>
						  <!-- Say a message if player found -->
							<BlackboardCheckInt value_A="{found}" value_B="1" return_on_mismatch="FAILURE">
								<Sequence>
									<TrackAction mode="TrackScan" rate="8" sound_track_mode="none" turn_base="1" />
									<AntennaAction rate="0" intensity="10" left_blink_pattern="01" right_blink_pattern="10" />
									<TextToSpeechActionClient msg1="Yay, I found you!" />
								</Sequence>
							</BlackboardCheckInt>
						</Sequence>
					</Fallback>
				</ForceSuccess>
				<!-- Say a message if player not found after search all locations -->
				<BlackboardCheckInt value_A="{found}" value_B="0" return_on_mismatch="SUCCESS">
					<Sequence>
						<TrackAction mode="Track" rate="3" sound_track_mode="any" turn_base="1" />
						<TextToSpeechActionClient msg1="Come out come out where ever you are!" />
						<ForceSuccess>
							<Timeout msec="20000">
								<KeepRunningUntilFailure>
									<Inverter>
										<Fallback ID="Detection">
											<ObjectDetectionAction class="person" pose="detected_Pose" min_confidence="0.85" />
											<HumanPoseDetect pose_lr_check="presence" min_points="12" expected_pose_left=""
												expected_pose_right="" detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
												pose_right_speech="{pose_right_speech}" />
										</Fallback>
									</Inverter>
								</KeepRunningUntilFailure>
							</Timeout>
						</ForceSuccess>
					</Sequence>
				</BlackboardCheckInt>
				<Sequence>
					<TextToSpeechActionClient msg1="Would you like to play again?" />
					<SpeechToTextActionClient text="{said}" />
					<TextCompareAction text="{said}" ck_for=".*(yes|yeah|okay|ok|sure).*" />
				</Sequence>
			</Sequence>
		</KeepRunningUntilFailure>
	</BehaviorTree>

<!-- Robot Follows -->
	<BehaviorTree ID="RobotFollow">
        <Sequence>
			<TrackAction mode="TrackScan" rate="8" sound_track_mode="any" turn_base="false"/>
            <SetBlackboard output_key="pose_set" value="0" />
            <SetBlackboard output_key="keep_playing" value="1" />
            <SetBlackboard output_key="said_pose_waiting" value="0" />
			<!-- start playing without asking-->
            <SetBlackboard output_key="go" value="1" />

			<ForceSuccess>
				<KeepRunningUntilFailure>
					<Fallback>
						<BlackboardCheckInt value_A="{keep_playing}" value_B="1" return_on_mismatch="FAILURE">
							<ReactiveSequence>
								<ForceSuccess>
									<Sequence>
										<WakeWordDetectedAction since_sec="3.0" />
										<!--TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone1.wav"/-->
										<SpeechToTextActionClient text="{said}" />
										<!--TextToSpeechActionClient msg1="" audio="https://elsabotdata.blob.core.windows.net/audio/tone2.wav"/-->
										<Fallback>
											<Sequence>
												<TextCompareAction text="{said}" ck_for=".*(stop|stay).*" />
												<SetBlackboard output_key="go" value="0" />
											</Sequence>                                    
											<Sequence>
												<TextCompareAction text="{said}" ck_for=".*(follow|come).*" />
												<SetBlackboard output_key="go" value="1" />
												<!-- Turn off base turn to sound -->
												<TrackAction mode="TrackScan" rate="8" sound_track_mode="any" turn_base="false"/>
											</Sequence>                                    
											<Sequence>
												<TextCompareAction text="{said}" ck_for=".*(quit|exit|end).*" />
												<SetBlackboard output_key="keep_playing" value="0" />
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
																<TextToSpeechActionClient msg1="I'll follow you.  Just say Elsabot, quit, to end the game." />
																<SetBlackboard output_key="moving" value="1" />
																<ReactiveSequence>
																	<ForceSuccess>
																		<Sequence>
																			<ObjectTrackerStatusAction ck_state="1" min_duration="1" position="tracked_position" />
																			<PublishPositionAsGoalAction position="{tracked_position}"/>
																		</Sequence>                                                                
																	</ForceSuccess>                                                          
																	<Nav2NavigateAction goal="0.0, 0.0, 0.0" behavior_tree="/home/elsabot/robot_ws/src/elsabot_4wd/nav_bt/follow_point.xml" />
																	<TextToSpeechActionClient msg1="I'll stay here for now." />    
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
															<TextToSpeechActionClient msg1="I'll stay here for now." />    
															<!-- Turn on base turn to sound -->
															<TrackAction mode="TrackScan" rate="8" sound_track_mode="any" turn_base="true"/>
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
												<!--TextToSpeechActionClient msg1="Just say 'elsabot follow', and I'll follow you around." /-->    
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
						</BlackboardCheckInt>
						<ForceFailure>
							<TextToSpeechActionClient msg1="That was fun, maybe we can play again later." />
						</ForceFailure>							
					</Fallback>                    
				</KeepRunningUntilFailure>            
			</ForceSuccess>				
        </Sequence>            
	</BehaviorTree>

	<BehaviorTree ID="MoveRobot">
		<Sequence name="SetGoal">
			<Nav2NavigateAction goal="{target}" />
		</Sequence>
	</BehaviorTree>

  <!-- Tree that asks player whether they want to play a certain game -->
	<BehaviorTree ID="AskGame">
		<Sequence>
			<SetBlackboard output_key="result" value="0" />
			<RetryUntilSuccessful num_attempts="2">
				<Sequence>
					<TextToSpeechActionClient msg1="{game_name}" />
					<SpeechToTextActionClient text="{said}" />
					<Inverter>
						<ReactiveSequence>
							<TextCompareAction text="{said}" ck_for="" />
							<TextToSpeechActionClient msg1="I'm sorry, but I didn't understand you." />
						</ReactiveSequence>
					</Inverter>

					<Fallback>
						<ReactiveSequence>
							<TextCompareAction text="{said}" ck_for=".*(yes|yeah|okay|ok|sure).*" />
							<Sequence>
								<SetBlackboard output_key="result" value="1" />
								<TextToSpeechActionClient msg1="Great! Let's play!" />
							</Sequence>
						</ReactiveSequence>
						<ReactiveSequence>
							<TextCompareAction text="{said}" ck_for=".*(no|nope|nah).*" />
							<!-- Will return success and end cause loop to finish -->
							<SetBlackboard output_key="dummy" value="0" />
						</ReactiveSequence>
						<ForceFailure>
							<TextToSpeechActionClient msg1="I'm sorry, but I didn't understand you." />
						</ForceFailure>
					</Fallback>
				</Sequence>
			</RetryUntilSuccessful>
			<BlackboardCheckInt value_A="{result}" value_B="1" return_on_mismatch="FAILURE">
				<SetBlackboard output_key="dummy" value="0" />
			</BlackboardCheckInt>
		</Sequence>
	</BehaviorTree>

  <!-- Menu for selecting the game to play -->
	<BehaviorTree ID="ChooseAndPlayGame">
		<Sequence>
			<SetBlackboard output_key="break" value="0" />
			<SetBlackboard output_key="first" value="1" />
			<RetryUntilSuccessful num_attempts="2">
				<BlackboardCheckInt value_A="{break}" value_B="0" return_on_mismatch="FAILURE">
					<Fallback>
						<Sequence>
							<SetBlackboard output_key="game_name" value="Do you want to play Robot Hide and Seek" />
							<SubTree ID="AskGame" game_name="game_name" />
							<SubTree ID="RobotSeek" stop_key="stop_key" />
							<TrackAction mode="Track" rate="3" sound_track_mode="none" turn_base="1" />
							<SetBlackboard output_key="break" value="1" />
						</Sequence>
						<Sequence>
							<SetBlackboard output_key="game_name" value="How about Robot Follow" />
							<SubTree ID="AskGame" game_name="game_name" />
							<SubTree ID="RobotFollow" stop_key="stop_key" />
							<SetBlackboard output_key="break" value="1" />
						</Sequence>

						<!--
						<Sequence>
							<SetBlackboard output_key="game_name" value="How about Robot Find" />
							<SubTree ID="AskGame" game_name="game_name" />
							<SubTree ID="RobotFind" stop_key="stop_key" />
						</Sequence>
						<Sequence>
							<SetBlackboard output_key="game_name" value="How about Robot Says?" />
							<SubTree ID="AskGame" game_name="game_name" />
							<SubTree ID="RobotSays" stop_key="stop_key" />
						</Sequence>
						-->
						<Sequence>
							<BlackboardCheckInt value_A="{first}" value_B="1" return_on_mismatch="FAILURE">
								<Sequence>
									<SetBlackboard output_key="first" value="0" />
									<TextToSpeechActionClient msg1="Would you like to hear the list of games again?" />
									<SpeechToTextActionClient text="{said}" />
									<TextCompareAction text="{said}" ck_for=".*(no|nope|nah).*" />
									<SetBlackboard output_key="break" value="1" />
								</Sequence>
							</BlackboardCheckInt>
						</Sequence>
					</Fallback>
				</BlackboardCheckInt>
			</RetryUntilSuccessful>
		</Sequence>
	</BehaviorTree>

  <!-- Main game menu asking whether to play a game -->
	<BehaviorTree ID="GameMenu">
		<Sequence>
			<SetBlackboard output_key="stop_key" value="0" />
			<Repeat num_cycles="3">
				<BlackboardCheckInt value_A="{stop_key}" value_B="0" return_on_mismatch="FAILURE">
					<Sequence>
						<Fallback name="get_answer">
							<Sequence>
								<AntennaAction rate="5" intensity="10" left_blink_pattern="10" right_blink_pattern="01" />
								<TextToSpeechActionClient msg1="Would you like to play a game?" />
								<SpeechToTextActionClient text="{said}" />
							</Sequence>
						</Fallback>

						<Fallback>
							<Sequence>
								<TextCompareAction text="{said}" ck_for="" />
								<TextToSpeechActionClient msg1="I'm sorry, but I didn't hear you" />
							</Sequence>
							<Sequence>
								<Fallback>
									<Sequence>
										<TextCompareAction text="{said}" ck_for=".*(yes|yeah|okay|ok|sure).*" />
										<TextToSpeechActionClient msg1="Ok!" />
										<ForceSuccess>
											<SubTree ID="ChooseAndPlayGame" stop_key="stop_key" />
										</ForceSuccess>
									</Sequence>
									<Sequence>
										<TextCompareAction text="{said}" ck_for=".*(no|nope|nah).*" />
										<TextToSpeechActionClient msg1="Ok, maybe we can play later." />
										<SetBlackboard output_key="stop_key" value="1" />
									</Sequence>
									<Sequence>
										<HeadTiltAction angle="20" dwell_ms="1500" />
										<TextToSpeechActionClient msg1="I'm sorry, I didn't understand." />
									</Sequence>

								</Fallback>
							</Sequence>
						</Fallback>
					</Sequence>
				</BlackboardCheckInt>
			</Repeat>
		</Sequence>
	</BehaviorTree>

  <!-- Top level tree.  If person detected or the wakeword is spoken, say hi and do the game menu. -->
	<BehaviorTree ID="MainTree">
		<Sequence>
			<SetBlackboard output_key="exit_key" value="0" />
			<SetBlackboard output_key="stop_key" value="0" />
			<SetBlackboard output_key="do_greeting" value="0" />
			<SetBlackboard output_key="do_menu" value="0" />
			<SetBlackboard output_key="person_detected" value="0" />
			<PoseDetectionControlAction enable="1" />
			<TrackAction mode="Track" rate="3" sound_track_mode="any" turn_base="1" />
			<AntennaAction rate="5" intensity="10" left_blink_pattern="11110" right_blink_pattern="11110" />

			<KeepRunningUntilFailure>
				<BlackboardCheckInt value_A="{exit_key}" value_B="0" return_on_mismatch="FAILURE">
					<ForceSuccess>
						<Sequence>

							<!-- Update person detection status and enable greeting and menu if person now detected. Apply some hysteresis... -->
							<Fallback>
								<BlackboardCheckInt value_A="{person_detected}" value_B="0" return_on_mismatch="FAILURE">
									<ForceSuccess>
										<Sequence>
											<ObjectTrackerStatusAction ck_state="1" min_duration="2" />
											<Sequence>
												<SetBlackboard output_key="person_detected" value="1" />
												<SetBlackboard output_key="do_greeting" value="1" />
												<SetBlackboard output_key="do_menu" value="1" />
											</Sequence>
										</Sequence>
									</ForceSuccess>
								</BlackboardCheckInt>
								<ForceSuccess>
									<Sequence>
										<ObjectTrackerStatusAction ck_state="0" min_duration="4" />
										<Sequence>
											<SetBlackboard output_key="person_detected" value="0" />
										</Sequence>
									</Sequence>
								</ForceSuccess>
							</Fallback>

							<!-- Update wake word detection and enable greeting and menu if heard -->
							<IfThenElse>
								<WakeWordDetectedAction since_sec="4.0" />
								<!-- Detected -->
								<Sequence>
									<AntennaAction rate="0" intensity="10" left_blink_pattern="01" right_blink_pattern="10" />
									<SetBlackboard output_key="do_greeting" value="1" />
									<SetBlackboard output_key="do_menu" value="1" />
								</Sequence>
								<SetBlackboard output_key="dummy" value="1" />
							</IfThenElse>

							<!-- Do the greeting and menu if a newly detected person, or the wake word heard -->
							<BlackboardCheckInt value_A="{do_greeting}" value_B="1" return_on_mismatch="SUCCESS">
								<Sequence>
									<SubTree ID="Greet" />
									<SetBlackboard output_key="do_greeting" value="0" />
								</Sequence>
							</BlackboardCheckInt>

							<BlackboardCheckInt value_A="{do_menu}" value_B="1" return_on_mismatch="SUCCESS">
								<Sequence>
									<ForceSuccess>
										<SubTree ID="GameMenu" stop_key="stop_key" />
									</ForceSuccess>
									<SetBlackboard output_key="do_menu" value="0" />
									<TrackAction mode="Track" rate="3" sound_track_mode="any" turn_base="1" />
								</Sequence>
							</BlackboardCheckInt>

						</Sequence>
					</ForceSuccess>
				</BlackboardCheckInt>
			</KeepRunningUntilFailure>
			<SubTree ID="Terminate" />
		</Sequence>
	</BehaviorTree>

</root>
