<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Action ID="GotoA" goal="{target}"/></BehaviorTree></root>
