<root BTCPP_format="4" main_tree_to_execute = "MainTree">
    <BehaviorTree ID="MainTree">
		<Repeat num_cycles="2">
            <Sequence>
                <LLCoordToLocalUTM ll_kml_path="/robot_ws/My_test_path1.kml" local_utm_coord_poses="{utm_coords}" />
                <Nav2FollowWayoints poses="{utm_coords}" calc_orientations="true" />
            </Sequence>
        </Repeat>
    </BehaviorTree>
</root>
