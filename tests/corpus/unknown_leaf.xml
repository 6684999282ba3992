<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Sequence><GotoA/><Fly/></Sequence></BehaviorTree></root>
