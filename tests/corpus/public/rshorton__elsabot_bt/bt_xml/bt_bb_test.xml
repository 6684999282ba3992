<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<BehaviorTree ID="MainTree">
		<KeepRunningUntilFailure>
			<Sequence>
  			<SetBlackboard output_key="test" value="1" />

			</Sequence>
		</KeepRunningUntilFailure>
	</BehaviorTree>
</root>
