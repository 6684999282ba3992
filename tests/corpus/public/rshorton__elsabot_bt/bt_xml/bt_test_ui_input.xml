<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
    <Sequence>          
      <Repeat num_cycles="999">
        <Delay delay_msec="1000">
          <ForceSuccess>
            <Sequence>
              <LogAction level="info" msg="Checking for run command" />
              <UIInputAction action="ck_changed" property="run" ck_value="true"/>
              <LogAction level="info" msg="Run is true" />
            </Sequence>
          </ForceSuccess>
        </Delay>
      </Repeat>
    </Sequence>
	</BehaviorTree>
</root>
