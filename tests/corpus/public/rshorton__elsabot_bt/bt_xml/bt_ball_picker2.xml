<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>          
        <DetectionProcessorCreateAction det="detector1" topic="/head/detected_targets" />
        <DetectionConfigureAction det="detector1" class_conf_mapping="ball 0.1" 
          min_det_count="5" drop_det_count="5" det_timeout="5000"
          pub_topic="/object_list_world" />
        <ArmGotoNamedPositionAction position="home" />
        <TextToSpeechActionClient msg1="All systems are go!"/>

      </Sequence>          

      <Sequence>          
        <Repeat num_cycles="999">
          <Sequence>
              <ForceSuccess>
                <Sequence>
                  <!-- Keep checking for balls in view until one or more are seen -->
                  <Delay delay_msec="3000">
                    <Sequence>
                      <!-- Try to select the closest ball -->
                      <DetectionSelectAction det="detector1" obj_class="ball" token="test1" obj_id="{obj_id}" count="{ball_count}"/>
                      <!-- Get the positions so they get printed in the console for debugging -->
                      <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="base_footprint"  position="{obj_pos}"/>
                      <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="xarm_base_link"  position="{obj_pos}"/>
                    </Sequence>
                  </Delay>

                  <LogAction level="info" msg="Checking for run command" arg1="goal" />
                  <!-- Check for the 'Go' button being press via the webui -->
                  <UIInputAction action="ck_changed" property="run" ck_value="true"/>
                  <!-- Button was pressed, run the pick and drop routine -->
                  <LogAction level="info" msg="Run is true" />
                  <UIInputAction action="set" property="stop" set_value="false"/>
                  <SetBlackboard output_key="init" value="1" />

                  <ReactiveSequence>
                    <UIInputAction action="ck_value" property="stop" ck_value="false"/>

                    <ForceSuccess>
  									  <BlackboardCheckInt value_A="{init}" value_B="1" return_on_mismatch="FAILURE">
                        <Sequence>
  	  									  <SetBlackboard output_key="init" value="0" />

                          <!-- Try to select the closest ball -->
                          <DetectionSelectAction det="detector1" obj_class="ball" token="test1" obj_id="{obj_id}" count="{ball_count}"/>
                          <!-- Get the positions so they get printed in the console for debugging -->
                          <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="base_footprint"  position="{obj_pos}"/>
                          <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="xarm_base_link"  position="{obj_pos}"/>

                          <TextToSpeechActionClient msg1="Looking for balls.  I see" msg2="{ball_count}"/>
                          <TextToSpeechActionClient msg1="Moving to the closest ball, ball id" msg2_ul="{obj_id}"/>
                        </Sequence>
  									  </BlackboardCheckInt>
                    </ForceSuccess>
                    
                    <!-- Move to the selected ball (action above) -->
                    <ReactiveSequence>
                      <Fallback>
                        <!-- Get the current position of the selected object relative to the base_footprint of the robot since the 
                              MoveToObjectAction controls the robot based on the relative position of the object from the robot -->
                        <DetectionGetPositionAction det="detector1" obj_id="{obj_id}"  coord_frame="base_footprint" position="{obj_pos}"/>
                        <SetBlackboard output_key="init" value="1" />
                        <ForceFailure>
                          <TextToSpeechActionClient msg1="Uh oh, I don't see ball id" msg2_ul="{obj_id}" msg3="anymore. I'll try another."/>
                        </ForceFailure>
                      </Fallback>
                      <!--MoveToObjectAction pose="{obj_pos}" velocity="0.15" target_dist="0.290" /-->
                      <MoveToObjectAction pose="{obj_pos}" velocity="0.2" target_dist="0.290" />
                    </ReactiveSequence>
                  </ReactiveSequence>

                  <LogAction level="info" msg="At ball to be picked" />  
                  <TextToSpeechActionClient msg1="I'm at the ball.  I'll pick it up now."/>

                  <!-- This will log the position relative to the base link for debug -->
                  <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="base_footprint"  position="{obj_pos}"/>
                  <!-- Get the position of the ball relative to the robot arm -->
                  <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="xarm_base_link" position="{obj_pos}"/>
                  <!-- Pickup the ball -->
                  <PickObjectAction position="{obj_pos}"/>
                  <!-- Move the arm and ball up away from the floor -->
                  <SetArmPositionAction position="0.0, -0.180, 0.240" orientation="0.0, 0, 0" />

                  <TextToSpeechActionClient msg1="I'll move to the ball bin now."/>
                  <!-- Move to the ball bin -->
                  <Nav2NavigateAction goal="1.50, -0.654, 90.0" />

                  <TextToSpeechActionClient msg1="I'm at the ball bin and will drop it in."/>
                  <!-- Extend the arm over the bin -->
                  <SetArmPositionAction position="0.0, -0.180, 0.240" orientation="100.0, 0, 0" />
                  <!-- Open the gripper and let the ball drop -->
                  <SetGripperPositionAction position="open" />

                  <!-- Close the grip otherwise a finger will be in collision with the body when stowing the arm -->
                  <SetGripperPositionAction position="close" />

                  <!-- Stow the arm out of the way -->
                  <ArmGotoNamedPositionAction position="home" />
                  <TextToSpeechActionClient msg1="Back to the pickup area!"/>

                  <!-- Move to pick area -->
                  <Nav2NavigateAction goal="0.633, -0.981, 90.0" />
                </Sequence>
              </ForceSuccess>
          </Sequence>
        </Repeat>
  		</Sequence>
		</Sequence>
	</BehaviorTree>
</root>
