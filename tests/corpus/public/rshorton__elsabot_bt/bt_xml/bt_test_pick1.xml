<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
      <Sequence>          
        <Repeat num_cycles="999">
          <Sequence>
              <ForceSuccess>
                <Sequence>
                  <Delay delay_msec="3000">
                    <LogAction level="info" msg="Checking for run command" arg1="goal" />
                  </Delay>                 
                  <UIInputAction action="ck_changed" property="run" ck_value="true"/>
                  <Action ID="TextToSpeechActionClient" msg1="Here we go!"/>
                  <LogAction level="info" msg="Run is true" />
                  <PickObjectTest1Action position="0.0, 0.0, 0.0" />
                  <LogAction level="info" msg="Finished pick" />  
                  <Action ID="TextToSpeechActionClient" msg1="I have the ball."/>
                </Sequence>
              </ForceSuccess>
          </Sequence>
        </Repeat>
  		</Sequence>
	</BehaviorTree>
</root>
