<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  FMVSS 201 pole test (thesis 5.2, dotsid-data.md section 4): the struck vehicle, 1697 kg with
  the hybrid DoTSID in the driver's seat, moving sideways at 29 km/h (8.06 m/s) into a rigid
  pole of 254 mm diameter at the driver's seat. The simplified struck side of
  vehicle_env.xml (vehicle body, seat, rigid door with FE trim and armrest). docs/dotsid.md 16.

  The run is in the frame of the vehicle's initial motion (Galilean: that frame is inertial,
  and everything here is the same in it): the vehicle and the dummy start at rest and the pole
  comes at them at POLE_SPEED along -y, its motion prescribed (MOTION.JOINT_VEL: a rigid pole
  fixed to the ground is a body of infinite mass, whose speed nothing changes). Why: the
  solver starts every free FE node at rest (no initial velocity for FE nodes), and the
  pre-stressed start settles the pelvis flesh with the bodies held; a dummy moving at 8 m/s
  would leave its flesh, foam and skin behind at the first step. Ground-frame speeds are
  these plus 8.06 m/s along +y; accelerations, loads, deformations and criteria are the same.

  What it simplifies, and why:
  - The vehicle's side structure at the pole (sill, B-pillar, roof rail, floor cross members)
    is a crush characteristic between the pole and the vehicle body (RESTRAINT.KELVIN along
    the line of travel, compression only, plastic): 120 kN at 100 mm, 170 kN at 250 mm,
    220 kN at 400 mm, rigid beyond 550 mm (the seat). 55 kJ of impact energy take about
    350 mm at a mean of about 160 kN (9.6 g), which is the range of the FMVSS 201 / 214 pole
    tests' vehicle pulses (peak 15 to 25 g over 60 to 90 ms). Not a contact with the pole's
    cylinder: a cylinder pushed deeper than its diameter into a plane is wholly behind it
    and the contact lets go (docs/theory-contact.md 1).
  - The pole strikes the door's outer face as a cylinder (SURFACE.CYLINDER, radius 0.127,
    vertical, 2 m long) against a plane, with the door's local crush (skin and beam) as the
    contact's characteristic: 40 kN at 20 mm, 80 kN at 60 mm. The door then moves with the
    pole less that crush: its intrusion is the vehicle's crush at the pole.
  - The pole's centre line at the head's centre of gravity (as FMVSS 201's pole test aims it),
    2 mm from the door: HEAD_CG_X = -0.057, the head's centre of gravity at the start (Head_pos
    at t = 0, -0.068, plus HEAD_CG). The first version aimed at -0.10, 43 mm behind it.
  - No curtain airbag, no window glass: the head strikes the pole if it reaches it
    (the head's ellipsoid, Head_cnt), nothing else.
  - The vehicle does not yaw or roll; no tyre friction; the door is rigid (one intrusion).
  - TIME_END 43 ms: at 44.2 ms an arm foam element, crushed between the torso and the door and
    pole, inverts (since the dummy's FE_MAX_STEP of 5 us stiffened the contacts; with the softer
    penalty of session 9 the deck ran 70 ms and the element inverted at 74.5 ms). The head's strike
    on the pole (56 to 61 ms in session 9's run) is not reached: HIC15 here is not the pole
    strike's, until the arm foam's inversion is solved (docs/dotsid.md 16.7).
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, FMVSS 201 pole, 1697 kg at 29 km/h into a 254 mm pole (thesis 5.2)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.043" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="VEH_MASS" VALUE="1697"/>
  <DEFINE VAR_NAME="POLE_SPEED" VALUE="29/3.6" DESCRIPTION="29 km/h, m/s"/>
  <DEFINE VAR_NAME="POLE_R" VALUE="0.127" DESCRIPTION="254 mm diameter"/>
  <DEFINE VAR_NAME="POLE_GAP" VALUE="0.002" DESCRIPTION="pole to the door's outer face at the start, m"/>
  <DEFINE VAR_NAME="HEAD_CG_X" VALUE="-0.057" DESCRIPTION="the pole's x in the seat frame, m: the head's centre of gravity at the start (see the header)"/>

  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    -9.81
        10   -9.81
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="PoleSpeed_fun" Y_SCALE="#POLE_SPEED">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    1
        10   1
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- the side structure's crush at the pole: compression only (elongation < 0), the 2 mm gap
       first; plastic, unloading at 5 MN/m -->
  <FUNCTION.XY NAME="SideCrush_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -0.652  -2.0e6
      -0.552  -3.0e5
      -0.402  -2.2e5
      -0.252  -1.7e5
      -0.102  -1.2e5
      -0.002   0
       1       0
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="SideCrush_chr" LOAD_FUNC="SideCrush_fun" HYS_MODEL="2" HYS_SLOPE="2.0e7"/>
  <!-- the door's local crush under the pole (skin, beam) -->
  <FUNCTION.XY NAME="DoorCrush_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0      0
      0.02   4.0e4
      0.06   8.0e4
      0.2    1.0e6
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="DoorCrush_chr" LOAD_FUNC="DoorCrush_fun" HYS_MODEL="2" HYS_SLOPE="1.0e9"/>
  <!-- the head on the pole: the head's skin over its skull (a Hybrid III-like head strikes a
       rigid surface at about 1 MN/m) -->
  <FUNCTION.XY NAME="HeadSkin_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0      0
      0.01   5.0e3
      0.02   2.0e4
      0.04   1.0e5
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="HeadSkin_chr" LOAD_FUNC="HeadSkin_fun" HYS_MODEL="2" HYS_SLOPE="5.0e6"/>

  <INCLUDE FILE="../dotsid/dotsid_dummy.xml"/>
  <INCLUDE FILE="vehicle_env.xml"/>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="DoTSID"/>

  <SYSTEM.MODEL ID="6" NAME="Pole" DESCRIPTION="rigid pole, 254 mm, prescribed at the closing speed">
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <ORIENTATION.SUCCESSIVE_ROT NAME="Vertical_ori" AXIS_1="Y" R1="pi/2"/>
    <BODY.RIGID ID="1" NAME="Pole_bod" MASS="50" INERTIA="50*2^2/12 50*2^2/12 50*0.127^2/2 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Pole_jnt">
      <CRDSYS_OBJECT_1.MB POS="#HEAD_CG_X #DOOR_OUT_Y+#POLE_R+#POLE_GAP 0.3" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Pole_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <MOTION.JOINT_VEL JOINT="Pole_jnt" DOF="D1" FUNC="PoleSpeed_fun"/>
    <SURFACE.CYLINDER NAME="Pole_srf" RADIUS="#POLE_R" LENGTH="2.0">
      <CRDSYS_OBJECT_1.MB BODY="Pole_bod" ORIENT="Vertical_ori"/>
    </SURFACE.CYLINDER>
    <SURFACE.ELLIPSOID NAME="Head_srf" SEMI_AXIS="0.100 0.078 0.110">
      <CRDSYS_OBJECT_1.MB BODY="/DoTSID/Head_bod" POS="#HEAD_ACC_POS"/>
    </SURFACE.ELLIPSOID>
  </SYSTEM.MODEL>
  <!-- the vehicle's side structure: the pole's centre to a point 0.5 m inboard on the body -->
  <RESTRAINT.KELVIN NAME="SideCrush_kel" CHAR="SideCrush_chr">
    <POINT_OBJECT_1.MB BODY="/Pole/Pole_bod"/>
    <POINT_OBJECT_2.MB BODY="/Vehicle/Vehicle_bod" POS="#HEAD_CG_X -0.5 0.3"/>
  </RESTRAINT.KELVIN>

  <CONTACT.MB_MB NAME="PoleDoor_cnt" MASTER_SURFACE="/Pole/Pole_srf" SLAVE_SURFACE="/Vehicle/DoorOuter_srf">
    <CONTACT_FORCE.CHAR CHAR="DoorCrush_chr"/>
  </CONTACT.MB_MB>
  <CONTACT.MB_MB NAME="PoleHead_cnt" MASTER_SURFACE="/Pole/Pole_srf" SLAVE_SURFACE="/Pole/Head_srf">
    <CONTACT_FORCE.CHAR CHAR="HeadSkin_chr"/>
  </CONTACT.MB_MB>

  <OUTPUT_CONTACT NAME="PoleDoor_load" CONTACT="PoleDoor_cnt" FILTER="CFC60"/>
  <OUTPUT_CONTACT NAME="PoleHead_load" CONTACT="PoleHead_cnt"/>
  <OUTPUT_RESTRAINT NAME="SideCrush_force" RESTRAINT="SideCrush_kel"/>
  <OUTPUT_BODY NAME="Pole_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Pole/Pole_bod"/></OUTPUT_BODY>
  <OUTPUT_JOINT_CONSTRAINT NAME="Pole_reaction" JOINT="/Pole/Pole_jnt" SELECT_OBJECT="CHILD"/>

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO>
