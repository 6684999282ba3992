<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Parallel success_count="1"><GotoA/><GotoB/></Parallel></BehaviorTree></root>
