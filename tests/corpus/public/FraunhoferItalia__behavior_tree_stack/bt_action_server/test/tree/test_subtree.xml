<root BTCPP_format="4">
    <!-- ////////// -->
    <BehaviorTree ID="SubTree">
        <Sequence>
            <Delay delay_msec="1000">
                <AlwaysSuccess />
            </Delay>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <!-- ////////// -->
</root>