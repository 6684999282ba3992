<root BTCPP_format="4">

  <BehaviorTree ID="MainTree">
    <Sequence>
      <IsBatteryFull full_threshold="90.0"/>
      <Navigate name="ToOffice" target="office"/>
      <Navigate name="ToFridge" target="fridge"/>
      <Navigate name="ToTable" target="table"/>
    </Sequence>
  </BehaviorTree>

</root>
