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
                      <LogAction level="info" msg="Checking for run command" arg1="goal" />
                      <UIInputAction action="ck_changed" property="run" ck_value="true"/>
                      <LogAction level="info" msg="Run is true" />
                      <TextToSpeechActionClient msg1="Here we go!"/>
                      <!--SetArmPositionAction position="0.0, -0.180, 0.240" orientation="0.0, 0, 0" /-->
                      <SetGripperPositionAction position="open25pct" />
                      <SetArmPositionAction position="0.0, -0.180, 0.240" orientation="100.0, 0, 0" />
                      <SetGripperPositionAction position="open" />

                    </Sequence>
                  </Delay>                    

                </Sequence>
              </ForceSuccess>
          </Sequence>
        </Repeat>
  		</Sequence>

		</Sequence>
    
	</BehaviorTree>
</root>
