"""Trees the CI-facing tests (exit codes, pre-commit hooks) share."""

# a tree that never completes: G F (root_s | root_f) is violated
NEVER_DONE = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <BatteryOK/>
      <KeepRunningUntilFailure>
        <AlwaysSuccess/>
      </KeepRunningUntilFailure>
    </Sequence>
  </BehaviorTree>
</root>
"""

# a tree with a finding for lint: OpenDoor is never ticked (AlwaysFailure ends the Sequence)
NEVER_TICKED = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysFailure/>
      <OpenDoor/>
    </Sequence>
  </BehaviorTree>
</root>
"""
