<?xml version="1.0" encoding="UTF-8" ?>
<root BTCPP_format="4" main_tree_to_execute="Grasp Planning">
  <!--//////////-->
  <BehaviorTree
    ID="Grasp Planning"
    _description="Find a feasible grasp pose out of a set of manually-defined grasp candidates, and move there"
    _favorite="false"
  >
    <Control ID="Sequence" name="TopLevelSequence">
      <SubTree ID="Clear Snapshot" _collapsed="true" />
      <SubTree ID="Look at Table" _collapsed="true" />
      <!--Take a snapshot so we have a visualization of the objects to use in grasp pose correction-->
      <SubTree ID="Take Wrist Camera Snapshot" _collapsed="true" />
      <SubTree ID="Open Gripper" _collapsed="true" />
      <Action ID="SwitchUIPrimaryView" primary_view_name="Visualization" />
      <Control ID="Sequence">
        <!--Define and visualize two grasp candidates-->
        <Action
          ID="CreatePoseStamped"
          orientation_xyzw="0;1;0;0"
          position_xyz="-0.04;.575;0.58"
          pose_stamped="{grasp_candidate_1}"
          reference_frame="world"
        />
        <Action ID="ResetVector" vector="{grasp_candidates}" />
        <Action
          ID="PushBackVector"
          input_vector="{grasp_candidates}"
          element="{grasp_candidate_1}"
          output_vector="{grasp_candidates}"
        />
        <Action
          ID="VisualizePose"
          marker_lifetime="0.000000"
          marker_name="grasp_candidate_1"
          marker_size="0.100000"
          pose="{grasp_candidate_1}"
        />
        <Action
          ID="CreatePoseStamped"
          orientation_xyzw="0;0.9848078;0.1736482;0"
          position_xyz="-0.04;.575;0.58"
          pose_stamped="{grasp_candidate_2}"
          reference_frame="world"
        />
        <Action
          ID="PushBackVector"
          input_vector="{grasp_candidates}"
          element="{grasp_candidate_2}"
          output_vector="{grasp_candidates}"
        />
        <Action
          ID="VisualizePose"
          marker_lifetime="0.000000"
          marker_name="grasp_candidate_2"
          marker_size="0.100000"
          pose="{grasp_candidate_2}"
        />
      </Control>
      <Control ID="Sequence">
        <!--Find a feasible grasp pose and move there-->
        <Action
          ID="InitializeMTCTask"
          task_id="pick_object"
          task="{pick_object_task}"
          timeout="-1.000000"
        />
        <Action ID="SetupMTCCurrentState" task="{pick_object_task}" />
        <Action
          ID="SetupMTCConnectWithProRRT"
          acceleration_scale_factor="1.000000"
          link_padding="0.000000"
          max_iterations="5000"
          planning_group_name="manipulator"
          seed="0"
          task="{pick_object_task}"
          trajectory_sampling_rate="100"
          velocity_scale_factor="1.000000"
        />
        <Action
          ID="SetupMTCBatchPoseIK"
          end_effector_group="moveit_ee"
          end_effector_link="grasp_link"
          ik_group="manipulator"
          ik_timeout_s="0.01"
          max_ik_solutions="1"
          monitored_stage="current state"
          target_poses="{grasp_candidates}"
          task="{pick_object_task}"
        />
        <Action
          ID="PlanMTCTask"
          solution="{pick_object_solution}"
          task="{pick_object_task}"
        />
        <SubTree
          ID="Wait for Trajectory Approval if User Available"
          solution="{pick_object_solution}"
          cartesian_path_links="grasp_link"
        />
        <SubTree ID="Execute MTC Solution" solution="{pick_object_solution}" />
      </Control>
    </Control>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Grasp Planning">
      <MetadataFields>
        <Metadata subcategory="Motion - Planning" />
        <Metadata runnable="true" />
      </MetadataFields>
    </SubTree>
  </TreeNodesModel>
</root>
