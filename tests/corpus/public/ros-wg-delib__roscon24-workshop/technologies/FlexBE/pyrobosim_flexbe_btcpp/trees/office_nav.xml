<root BTCPP_format="4">

  <BehaviorTree ID="OfficeNavTree">
    <Sequence>
      <Navigate name="ToOffice2" target="office"/>
    </Sequence>
  </BehaviorTree>

</root>
