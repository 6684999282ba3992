<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
    <Sequence>
      <Sequence>          
        <DetectionProcessorCreateAction det="detector1" topic="/head/detected_targets" />
        <DetectionConfigureAction det="detector1" class_conf_mapping="ball 0.1" 
          min_det_count="5" drop_det_count="5" det_timeout="5000" spatial_tolerance="0.1"
          coord_frame="map" pub_topic="/object_list_world" pub_topic_frame="map" />
        <ArmGotoNamedPositionAction position="home" />
        <TextToSpeechActionClient msg1="All systems are go!"/>
      </Sequence>          

      <Sequence>          
        <Repeat num_cycles="999">
          <Sequence>
              <ForceSuccess>
                <Sequence>
                  <Delay delay_msec="3000">
                    <Sequence>
                      <DetectionSelectAction det="detector1" obj_class="ball" token="test1" obj_id="{obj_id}"/>
                      <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="base_footprint"  position="{obj_pos}"/>
                      <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="xarm_base_link"  position="{obj_pos}"/>
                    </Sequence>
                  </Delay>                    
                  <LogAction level="info" msg="Checking for run command" arg1="goal" />
                  <UIInputAction action="ck_changed" property="run" ck_value="true"/>
                  <LogAction level="info" msg="Run is true" />
                  <TextToSpeechActionClient msg1="Here we go!"/>
    							<ReactiveSequence>
                    <!-- Get the current position of the selected object relative to the base_footprint of the robot since the 
                         MoveToObjectAction controls the robot based on the relative position of the object from the robot -->
                    <DetectionGetPositionAction det="detector1" obj_id="{obj_id}"  coord_frame="base_footprint" position="{obj_pos}"/>
                    <MoveToObjectAction pose="{obj_pos}" velocity="0.2" target_dist="0.300" />
                  </ReactiveSequence>
                  <LogAction level="info" msg="At goal" />  
                  <TextToSpeechActionClient msg1="I'm at the ball.  I'll pick it up."/>

                  <!-- This will log the position relative to the base link for debug -->
                  <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="base_footprint"  position="{obj_pos}"/>
                  <DetectionGetPositionAction det="detector1" obj_id="{obj_id}" coord_frame="xarm_base_link" position="{obj_pos}"/>
                  <PickObjectAction position="{obj_pos}" drop_position="0.010, 0.0, 0.260"/>
                  <SetArmPositionAction position="0.0, -0.180, 0.240" orientation="0.0, 0, 0" />

                  <TextToSpeechActionClient msg1="I'll put the ball into the bin."/>
                  <Nav2NavigateAction goal="1.34, -1.24, 270.0" />

                  <SetArmPositionAction position="0.0, -0.180, 0.240" orientation="100.0, 0, 0" />
                  <SetGripperPositionAction position="open" />
                  <ArmGotoNamedPositionAction position="home" />
                  <TextToSpeechActionClient msg1="Let's do that again!"/>

                  <Nav2NavigateAction goal="0.633, -0.981, 45.0" />
                  <!--TextToSpeechActionClient msg1="Click Go when you're ready."/-->
                  
                  <!-- Nav2NavigateAction goal="{goal}" /-->
                  <!-- RobotSpin angle="{goal_yaw}" angular_units="rad" /-->
                  <!--RobotMoveToObjectAction det="detector1" obj_id="{obj_id}" velocity="0.02" target_dist="0.24" /-->
                </Sequence>
              </ForceSuccess>
          </Sequence>
        </Repeat>
  		</Sequence>

		</Sequence>
    
	</BehaviorTree>
</root>
