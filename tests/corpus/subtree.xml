<root BTCPP_format="4"><BehaviorTree ID="MainTree"><SubTree ID="Other"/></BehaviorTree><BehaviorTree ID="Other"><GotoA/></BehaviorTree></root>
