<root BTCPP_format="4">

  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Navigate name="ToTrash" target="dumpster"/>
        <Sequence>
          <Navigate name="ToTrashRoomDoor" target="hall_dining_trash"/>
          <Open target="hall_dining_trash"/>
          <Navigate name="ToTrash" target="dumpster"/>
        </Sequence>
      </Fallback>
      <Open target="dumpster"/>
      <SubTree ID="DisposeWaste" waste_location="desk" waste="waste0"/>
      <SubTree ID="DisposeWaste" waste_location="bin" waste="waste1"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="DisposeWaste">
    <Sequence>
        <Navigate name="ToDesk" target="{waste_location}"/>
        <PickObject name="PickDeskWaste" object="{waste}"/>
        <Navigate name="ToTrash" target="dumpster"/>
        <PlaceObject name="PlaceDeskWaste" object="{waste}"/>
    </Sequence>
  </BehaviorTree>

</root>
