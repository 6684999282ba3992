<root BTCPP_format="4">
    <BehaviorTree ID="MainTree">
        <Fallback>
            <ReactiveSequence>
                <PongReceivedExecutorNode force_pong="{ping_start}" last_pong_id="{pong_id}"/>
                <Repeat num_cycles="{num_publish}">
                    <PingNode num_pings="1" last_ping_id="{ping_id}"/>
                </Repeat>
            </ReactiveSequence>
            <LogStatusNode message="No ping received" print_ping_pong="True" ping_id="{ping_id}" pong_id="{pong_id}"/>
        </Fallback>
    </BehaviorTree>
</root>
