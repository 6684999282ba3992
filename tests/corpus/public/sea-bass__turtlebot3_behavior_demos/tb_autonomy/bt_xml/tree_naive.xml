<root BTCPP_format="4">
    <!-- Behavior tree that looks for objects by naively looking through locations. -->
    <BehaviorTree ID="MainTree">
        <Sequence name="main_loop">
            <SetLocations                   name="set_locations" num_locs="{num_locs}" loc_names="{loc_names}" loc_poses="{loc_poses}"/>
            <Fallback>
                <Sequence                   name="search_location1">
                    <GoToPose               name="go_to_location1"    loc_poses="{loc_poses}" loc="location1"/>
                    <LookForObject          name="look_for_obj_in_location1" />
                </Sequence>
                <Sequence                   name="search_location2">
                    <GoToPose               name="go_to_location2"    loc_poses="{loc_poses}" loc="location2"/>
                    <LookForObject          name="look_for_obj_in_location2" />
                </Sequence>
                <Sequence                   name="search_location3">
                    <GoToPose               name="go_to_location3"    loc_poses="{loc_poses}" loc="location3"/>
                    <LookForObject          name="look_for_obj_in_location3" />
                </Sequence>
                <Sequence                   name="search_location4">
                    <GoToPose               name="go_to_location4"    loc_poses="{loc_poses}" loc="location4"/>
                    <LookForObject          name="look_for_obj_in_location4" />
                </Sequence> 
            </Fallback>
        </Sequence>
    </BehaviorTree>

    <!-- Description of Node Models (used by Groot2) -->
    <TreeNodesModel>
        <Action ID="SetLocations">
            <output_port name="num_locs"/>
            <output_port name="loc_names"/>
            <output_port name="loc_poses"/>
        </Action>
        <Action ID="GoToPose">
            <input_port name="loc"/>
            <input_port name="loc_poses"/>
        </Action>
        <Action ID="LookForObject"/>
    </TreeNodesModel>
</root>
