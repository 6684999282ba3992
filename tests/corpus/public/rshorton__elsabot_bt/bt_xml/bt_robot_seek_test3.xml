<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<Sequence>
			<Nav2ClearGlobalCostMap />
			<!-- RobotSeekInitAction
				search_poses="-4.3,-4,180.0;-4.7,-6.6,270.0;-6.0,-4.2,206.0" /--->
      <!-- RobotSeekInitAction
        search_poses="-4.3,-4,180.0;0.75,-3.7,206.0;0.71,-6.0,206.0;-4.7,-6.6,270.0;-6.0,-4.2,206.0;-6.4,-1.9,0.0;-8.0,1.5,90.0;-4.4,0.95,218.0" /-->
      <RobotSeekInitAction
        search_poses="-4.3,-4,180.0;-4.7,-6.6,270.0;-6.0,-4.2,206.0;-6.4,-1.9,0.0;-8.0,1.5,90.0;-4.4,0.95,218.0" />

			<KeepRunningUntilFailure>
				<Sequence>
					<RobotSeekNextSearchPose next_goal="{next_goal}" goal_speech="{goal_speech}" />
					<SubTree ID="MoveRobot" target="next_goal" />
					<TextToSpeechActionClient msg1="{goal_speech}" />
					<Sequence>
             <Fallback>
               <Sequence>
								<ReactiveSequence>
									<Inverter>
										<HumanPoseDetect pose_lr_check="presence" expected_pose_left="" expected_pose_right=""
											detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
											pose_right_speech="{pose_right_speech}" />
									</Inverter>
									<RobotSpin angle="340" velocity="0.5" />
								</ReactiveSequence>
								<Sequence>
                   <TextToSpeechActionClient msg1="I didn't see anyone." />
								</Sequence>
							</Sequence>
							<Sequence>
								<HumanPoseDetect pose_lr_check="presence" expected_pose_left="" expected_pose_right=""
									detected_person="{detected_person}" pose_left_speech="{pose_left_speech}"
									pose_right_speech="{pose_right_speech}" />
								<TextToSpeechActionClient msg1="Hi there! I found you!" />
							</Sequence>
						</Fallback>
					</Sequence>
				</Sequence>
			</KeepRunningUntilFailure>
		</Sequence>
	</BehaviorTree>

	<BehaviorTree ID="MoveRobot">
		<Sequence name="SetGoal">
			<Nav2NavigateAction goal="{target}" />
		</Sequence>
	</BehaviorTree>
</root>


