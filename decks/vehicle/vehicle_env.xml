<?xml version="1.0" encoding="UTF-8"?>
<!--
  The simplified struck side of a vehicle that the FMVSS 214 and FMVSS 201 decks share (thesis
  chapter 5; the source used a GM finite-element vehicle model that is not available): the
  vehicle body, the seat and the front door with its trim and armrest, around the hybrid
  DoTSID seated as in the LGI tests. System /Vehicle. docs/dotsid.md section 16.

  Frames: the vehicle body's frame is the dummy's seat frame at the start (origin on the seat
  surface under the H-point, x forward, y towards the struck (left, driver's) side, z up); the
  door's and armrest's frames start there too, so their meshes (decks/vehicle/mesh/) are written
  in seat-frame coordinates.

  What it is, and why:
  - Vehicle_bod: ONE rigid body, the struck vehicle's mass less the dummy's and the door's
    (VEH_MASS: the whole vehicle with the dummy and the door, 1697 kg, thesis 5.1), on a
    translational joint along y to the reference space, free: a lateral impact moves it
    sideways, and over the 60 to 80 ms of an impact the tyres' lateral friction (about 0.7 g
    x 1697 kg = 12 kN) is a few per cent of the structure's 100 to 300 kN: left out. No yaw or
    roll (a 1-D model of the lateral pulse at the dummy's seat).
  - The seat: a rigid bench plane on the vehicle at z = 0 with friction 0.05 (the dummy seated on
    two Teflon sheets, as in the LGI tests and the FMVSS 214 SID seating), and a seat back
    plane 1 mm behind the pelvis skin's rear face (x = -0.151): the hybrid dummy has no FE
    back above the pelvis, so the seat back holds the pelvis only; over the run the torso is held
    by its lumbar spine (no head tape in a vehicle).
  - Door_bod: the door's structure (outer skin, intrusion beam, inner panel), one rigid body of
    DOOR_MASS = 25 kg (a front door of a mid-size car without glass and trim is 20 to 30 kg),
    on a translational joint to the vehicle along -y (D1: the intrusion, positive inwards).
    Its attachment (hinges, latch, the beam's ends in the pillars) is RESTRAINT.JOINT on D1:
    stiff outwards (the door frame), inwards rising to 20 kN at 30 mm and 25 kN beyond
    (the hinges and latch yield, the beam bends), plastic (HYS_MODEL 2). A rigid door moves as
    a whole: the real door wraps around the pole or the barrier's face, most at the impact
    point; here its intrusion is one number, the same at the shoulder and at the pelvis.
  - The door's inner face, 120 mm outboard of the arm foam's outer face (shoulder to trim
    gaps in mid-size cars are 100 to 150 mm): the trim (DoorTrim, HEXA8 FOAM) 30 mm deep over
    600 x 650 mm, its back face supported on the door's inner panel.
  - The armrest with the lower trim's pelvis pad under it: a rigid face (NULL membranes on
    Armrest_bod, 2 kg), 150 mm front to back and from the trim's bottom to z = 0.175, 80 mm
    from the pelvis skin, on a translational joint to the door whose characteristic is its
    crush (8 kN at 10 mm, 10 kN at 80 mm, bottomed by 120 mm; plastic). Not an FE foam block:
    the pelvis skin folded under a crushing foam face at 8 to 11 m/s (inverted shells, 25 to
    37 ms in), where it stands the LGI and EBS plates' rigid faces. Materials and the reasons
    for the sizes: docs/dotsid.md 16.1 and decks/tools/dotsid_mesh.cpp.
  - The door's outer face at y = 0.536 (a 120 mm door from the inner panel at 0.416): the
    case decks put what strikes it there (a pole, a barrier).

  A case deck defines, before including it, VEH_MASS (kg) and what strikes the door, and
  includes ../dotsid/dotsid_dummy.xml and ../dotsid/dotsid_mb_sensors.xml itself.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <GROUP_DEFINE NAME="Vehicle">
    <DEFINE VAR_NAME="VEH_MASS" VALUE="1697" REDEFINE="IGNORE" DESCRIPTION="struck vehicle with the dummy and the door, kg (thesis 5.1)"/>
    <DEFINE VAR_NAME="DUMMY_MASS" VALUE="83.155" DESCRIPTION="the hybrid DoTSID, kg (docs/dotsid.md 9.3)"/>
    <DEFINE VAR_NAME="DOOR_MASS" VALUE="25" DESCRIPTION="the door's structure, kg (its trim and armrest add their FE mass)"/>
    <DEFINE VAR_NAME="ARMREST_MASS" VALUE="2" DESCRIPTION="the armrest with its pelvis pad, kg"/>
    <DEFINE VAR_NAME="BODY_MASS" VALUE="#VEH_MASS - #DUMMY_MASS - #DOOR_MASS - #ARMREST_MASS"/>
    <DEFINE VAR_NAME="DOOR_OUT_Y" VALUE="0.536" DESCRIPTION="the door's outer face, y in the seat frame, m"/>
    <DEFINE VAR_NAME="TRIM_Y" VALUE="0.386" DESCRIPTION="the trim's inner face, m: 120 mm outboard of the arm foam (0.266)"/>
    <DEFINE VAR_NAME="ARMREST_Y" VALUE="0.261" DESCRIPTION="the armrest's face, m: 80 mm outboard of the pelvis skin (0.181)"/>
    <DEFINE VAR_NAME="SEAT_FRIC" VALUE="0.05" DESCRIPTION="two Teflon sheets"/>
  </GROUP_DEFINE>

  <FUNCTION.XY NAME="DoorHinge_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -0.01   -1.0e5
       0       0
       0.01    1.0e4
       0.03    2.0e4
       1.0     2.5e4
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="DoorHinge_chr" LOAD_FUNC="DoorHinge_fun" HYS_MODEL="2" HYS_SLOPE="1.0e9"/>

  <!-- the trim: a polypropylene panel on a polyurethane energy-absorbing pad, as one foam of
       100 kg/m^3 (1.2 kg over the 0.39 m^2); plateau 0.2 MPa -->
  <FUNCTION.XY NAME="DoorTrim_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -3.0   -5.0e7
      -2.3   -1.0e7
      -1.6   -1.0e6
      -0.9   -2.0e5
      -0.05  -4.0e4
       0      0
       1      8.0e5
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- the armrest's crush into the door (its plastic shell and the pelvis pad's foam): 8 kN at
       10 mm, 10 kN at 80 mm, bottomed (1 MN) by 120 mm; stiff outwards from its mount -->
  <FUNCTION.XY NAME="ArmrestCrush_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -0.01   -1.0e5
       0       0
       0.01    8.0e3
       0.08    1.0e4
       0.10    1.0e5
       0.12    1.0e6
       1.0     1.0e6
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="ArmrestCrush_chr" LOAD_FUNC="ArmrestCrush_fun" HYS_MODEL="2" HYS_SLOPE="2.0e8"/>

  <SYSTEM.MODEL ID="5" NAME="Vehicle" DESCRIPTION="simplified struck vehicle: body, seat, door">
    <ORIENTATION.SUCCESSIVE_ROT NAME="Lateral_ori" AXIS_1="Z" R1="pi/2"/>
    <ORIENTATION.SUCCESSIVE_ROT NAME="Inward_ori" AXIS_1="Z" R1="-pi/2"/>
    <!-- the body: CoG on the car's centre line, 0.37 m inboard of the driver's H-point; a
         4.8 x 1.8 x 1.4 m box for an inertia the translational joint never uses -->
    <BODY.RIGID ID="1" NAME="Vehicle_bod" MASS="#BODY_MASS" CENTRE_OF_GRAVITY="0.3 -0.37 0.2"
                INERTIA="#BODY_MASS*(1.8^2+1.4^2)/12 #BODY_MASS*(4.8^2+1.4^2)/12 #BODY_MASS*(4.8^2+1.8^2)/12 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Vehicle_jnt">
      <CRDSYS_OBJECT_1.MB POS="0 0 0" ORIENT="Lateral_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Vehicle_bod" ORIENT="Lateral_ori"/>
    </JOINT.TRAN>
    <!-- the door: CoG at mid-depth of its 120 mm; a 1.0 x 0.12 x 0.8 m plate -->
    <BODY.RIGID ID="2" NAME="Door_bod" MASS="#DOOR_MASS" CENTRE_OF_GRAVITY="0 0.476 0.25"
                INERTIA="#DOOR_MASS*(0.12^2+0.8^2)/12 #DOOR_MASS*(1.0^2+0.8^2)/12 #DOOR_MASS*(1.0^2+0.12^2)/12 0 0 0"/>
    <JOINT.TRAN ID="2" NAME="Door_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Vehicle_bod" POS="0 0 0" ORIENT="Inward_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Door_bod" ORIENT="Inward_ori"/>
    </JOINT.TRAN>
    <RESTRAINT.JOINT NAME="DoorHinge_res" JOINT="Door_jnt" Q1_CHAR="DoorHinge_chr"/>

    <!-- the seat cushion (normal +z) and seat back (normal +x), on the vehicle -->
    <SURFACE.PLANE NAME="Seat_srf" BODY="Vehicle_bod" POINT_1="-0.4 -0.5 0" POINT_2="0.6 -0.5 0" POINT_3="-0.4 0.5 0"/>
    <SURFACE.PLANE NAME="SeatBack_srf" BODY="Vehicle_bod" POINT_1="-0.152 -0.3 0" POINT_2="-0.152 0.3 0" POINT_3="-0.152 -0.3 0.8"/>
    <!-- the door's outer face (normal +y, outwards), x +-0.5 and z -0.25 .. 0.60 -->
    <SURFACE.PLANE NAME="DoorOuter_srf" BODY="Door_bod" POINT_1="-0.5 #DOOR_OUT_Y -0.25" POINT_2="-0.5 #DOOR_OUT_Y 0.60"
                   POINT_3="0.5 #DOOR_OUT_Y -0.25"/>

    <FE_MODEL ID="1" NAME="Door_fem">
      <CRDSYS_OBJECT_1.MB BODY="Door_bod"/>
      <!-- the dummy's FE step (docs/dotsid.md 10.3): the trim's contacts with the arm foam are penalties -->
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/door_trim.xml"/>
      <MATERIAL.FOAM ID="1" NAME="DoorTrim_mat" DENSITY="100" LOAD_FUNC="DoorTrim_fun" HYS_MODEL="2"/>
      <PROPERTY.SOLID8 ID="1" NAME="Door_prp"/>
      <PART ID="1" NAME="DoorTrim_prt" MATERIAL="DoorTrim_mat" PROPERTY="Door_prp"/>
      <GROUP_FE NAME="Door_grp" PART_LIST="DoorTrim_prt"/>
      <SUPPORT NAME="DoorPanel_sup" BODY="Door_bod" GROUP_LIST="DoorPanel_nod"/>
    </FE_MODEL>

    <!-- the armrest: a rigid face on its own body, crushing into the door along +y -->
    <BODY.RIGID ID="3" NAME="Armrest_bod" MASS="#ARMREST_MASS" CENTRE_OF_GRAVITY="-0.025 0.32 0.06"
                INERTIA="#ARMREST_MASS*(0.12^2+0.225^2)/12 #ARMREST_MASS*(0.15^2+0.225^2)/12 #ARMREST_MASS*(0.15^2+0.12^2)/12 0 0 0"/>
    <JOINT.TRAN ID="3" NAME="Armrest_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Door_bod" POS="0 0 0" ORIENT="Lateral_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Armrest_bod" ORIENT="Lateral_ori"/>
    </JOINT.TRAN>
    <RESTRAINT.JOINT NAME="ArmrestCrush_res" JOINT="Armrest_jnt" Q1_CHAR="ArmrestCrush_chr"/>
    <FE_MODEL ID="2" NAME="Armrest_fem">
      <CRDSYS_OBJECT_1.MB BODY="Armrest_bod"/>
      <INCLUDE FILE="mesh/armrest_face.xml"/>
      <MATERIAL.NULL ID="1" NAME="ArmrestFace_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="ArmrestFace_prt" MATERIAL="ArmrestFace_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="ArmrestFace_prt"/>
      <SUPPORT NAME="Face_sup" BODY="Armrest_bod" GROUP_LIST="Armrest_nod"/>
    </FE_MODEL>
  </SYSTEM.MODEL>

  <CONTACT.MB_FE NAME="Seat_cnt" MASTER_SURFACE="/Vehicle/Seat_srf" SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp"
                 FRIC_COEF="#SEAT_FRIC"/>
  <CONTACT.MB_FE NAME="SeatBack_cnt" MASTER_SURFACE="/Vehicle/SeatBack_srf" SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp"
                 FRIC_COEF="#SEAT_FRIC"/>
  <!-- the door's trim on the arm foam and the armrest's face on the pelvis skin (friction 0.2, as
       the LGI and EBS plates' on the dummy); the door master, the FE penalty (no characteristic) -->
  <CONTACT.FE_FE NAME="DoorArm_cnt" MASTER_SURFACE="/Vehicle/Door_fem/Door_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <CONTACT.FE_FE NAME="DoorPelvis_cnt" MASTER_SURFACE="/Vehicle/Armrest_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="0.2"/>

  <OUTPUT_CONTACT NAME="DoorArm_load" CONTACT="DoorArm_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="DoorPelvis_load" CONTACT="DoorPelvis_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="Seat_load" CONTACT="Seat_cnt"/>
  <OUTPUT_CONTACT NAME="SeatBack_load" CONTACT="SeatBack_cnt"/>
  <OUTPUT_BODY NAME="Vehicle_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Vehicle/Vehicle_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Vehicle_acc" SIGNAL_TYPE="LIN_ACC" FILTER="CFC60"><CRDSYS_OBJECT_1.MB BODY="/Vehicle/Vehicle_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Door_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Vehicle/Door_bod"/></OUTPUT_BODY>
  <OUTPUT_JOINT_DOF NAME="Door_intrusion" JOINT="/Vehicle/Door_jnt"/>
  <OUTPUT_BODY NAME="Armrest_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Vehicle/Armrest_bod"/></OUTPUT_BODY>
  <OUTPUT_JOINT_DOF NAME="Armrest_crush" JOINT="/Vehicle/Armrest_jnt"/>
  <OUTPUT_RESTRAINT NAME="ArmrestCrush_force" RESTRAINT="/Vehicle/ArmrestCrush_res"/>
  <OUTPUT_RESTRAINT NAME="DoorHinge_force" RESTRAINT="/Vehicle/DoorHinge_res"/>
  <OUTPUT_BODY NAME="Pelvis_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Thorax_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Head_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Head_bod"/></OUTPUT_BODY>
  <!-- the struck faces where the door meets them, as points of their bodies (as ebs_common.xml) -->
  <OUTPUT_BODY NAME="PelvisSide_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.022 0.181 0.050"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="ArmFoamFace_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod" POS="0.020 0.266 0.134"/></OUTPUT_BODY>
</MADYMO_INCLUDE>
