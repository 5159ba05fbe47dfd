<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  FMVSS 214 dynamic side impact (thesis 5.1, dotsid-data.md section 4): a 1358 kg moving
  deformable barrier (MDB) into the left side of a stationary 1697 kg vehicle, the hybrid
  DoTSID in the struck-side front seat. The simplified struck side of vehicle_env.xml (vehicle
  body, seat, rigid door with FE trim and armrest). docs/dotsid.md 16.

  The choice: (a), the barrier as a body that strikes a door and a vehicle that both move, not
  (b), a door driven by a prescribed velocity profile. Why: the vehicle has no measured door
  pulse to prescribe (the source's came from a GM FE model we do not have), and a prescribed
  door does work from outside the model, so neither momentum nor energy could be checked. With
  (a) the door's speed comes out of the barrier's and the vehicle's masses and the two crush
  characteristics, momentum is shared between the 1358 and 1697 kg (and the dummy), and the
  energy balance closes inside the model (tests/solver/test_dotsid_vehicle.cpp).

  What it simplifies, and why:
  - The MDB: one rigid body of 1358 kg on a translational joint along -y, free, at MDB_SPEED =
    the lateral component of FMVSS 214's 54 km/h crabbed at 27 degrees, 54 cos 27 = 48.1 km/h
    (13.36 m/s). The crab's 24.5 km/h along the car (x) is left out: in this 1-D lateral model
    it would only slide the barrier's face along the door.
  - The barrier's honeycomb face and the vehicle's side structure it strikes (sill, B-pillar,
    floor cross members), in series, as one crush characteristic between the barrier and the
    vehicle body (RESTRAINT.KELVIN along the line of travel, compression only, plastic):
    150 kN at 100 mm, 200 kN at 300 mm, 300 kN at 500 mm, rigid beyond 600 mm. The 67 kJ the
    two masses lose in a plastic impact (their common speed 5.93 m/s) take about 330 mm.
  - The barrier's face on the door: its honeycomb and the door's skin as a second such
    characteristic between the barrier and the door, 25 kN at 20 mm, 35 kN at 100 mm, 50 kN at
    200 mm, rigid beyond 300 mm (chosen, not measured: the door's speed then rises to the
    barrier's over about 25 ms, as FMVSS 214 door pulses of 8 to 10 m/s at 20 to 30 ms do).
    The door's hinges give at 20 to 25 kN: the door is driven by the barrier through that
    crush, its intrusion the barrier's travel into the vehicle less it. (With 40 kN at 20 mm
    the door took the barrier's 12 m/s by 12 ms and struck the pelvis at it: the pelvis skin
    inverted at 24 ms.)
  - Both start 2 mm apart (the barrier's face 2 mm from the door's outer face).
  - The vehicle does not yaw or roll; no tyre friction; the door is rigid (one intrusion).
    The head has no window, curtain or B-pillar to strike: HIC is of its swing alone.
  - TIME_END 36 ms: after the ribs' (30 ms) and the pelvis' (32.5 ms) peaks. At 37.2 ms an arm foam
    element, crushed between the torso and the door trim, inverts (since the dummy's FE_MAX_STEP
    of 5 us stiffened the contacts, docs/dotsid.md 10.3; the deck ran 50 ms before).
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, FMVSS 214, 1358 kg MDB at 48.1 km/h lateral into a 1697 kg vehicle (thesis 5.1)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.036" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="VEH_MASS" VALUE="1697"/>
  <DEFINE VAR_NAME="MDB_MASS" VALUE="1358" DESCRIPTION="FMVSS 214 moving deformable barrier, kg"/>
  <DEFINE VAR_NAME="MDB_SPEED" VALUE="54/3.6*cos(27*pi/180)" DESCRIPTION="lateral component of 54 km/h crabbed 27 degrees, m/s"/>
  <DEFINE VAR_NAME="MDB_GAP" VALUE="0.002" DESCRIPTION="barrier face to the door's outer face at the start, m"/>

  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    -9.81
        10   -9.81
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- honeycomb and side structure in series: compression only, the 2 mm gap first; plastic -->
  <FUNCTION.XY NAME="SideCrush_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -0.702  -3.0e6
      -0.602  -4.0e5
      -0.502  -3.0e5
      -0.302  -2.0e5
      -0.102  -1.5e5
      -0.002   0
       1       0
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="SideCrush_chr" LOAD_FUNC="SideCrush_fun" HYS_MODEL="2" HYS_SLOPE="3.0e7"/>
  <!-- the barrier's face on the door: its honeycomb and the door's skin and beam, wrapping,
       25 kN at 20 mm (the hinges' 20 to 25 kN: the door hardly moves until its skin has
       crushed), 35 kN at 100 mm, 50 kN at 200 mm, rigid beyond 300 mm (chosen, not measured:
       the door's speed then rises to the barrier's over 25 ms, as FMVSS 214 door pulses of
       8 to 10 m/s at 20 to 30 ms do) -->
  <FUNCTION.XY NAME="DoorCrush_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -0.402  -3.0e6
      -0.302  -1.0e6
      -0.252  -1.0e5
      -0.202  -5.0e4
      -0.102  -3.5e4
      -0.022  -2.5e4
      -0.002   0
       1       0
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.LOAD NAME="DoorCrush_chr" LOAD_FUNC="DoorCrush_fun" HYS_MODEL="2" HYS_SLOPE="1.0e9"/>

  <INCLUDE FILE="../dotsid/dotsid_dummy.xml"/>
  <INCLUDE FILE="vehicle_env.xml"/>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="DoTSID"/>

  <SYSTEM.MODEL ID="7" NAME="MDB" DESCRIPTION="FMVSS 214 moving deformable barrier">
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <!-- frame at the face's centre; a 4.1 x 1.7 x 1.2 m barrier (its inertia unused) behind it -->
    <BODY.RIGID ID="1" NAME="MDB_bod" MASS="#MDB_MASS" CENTRE_OF_GRAVITY="0 1.5 0"
                INERTIA="#MDB_MASS*(4.1^2+1.2^2)/12 #MDB_MASS*(1.7^2+1.2^2)/12 #MDB_MASS*(4.1^2+1.7^2)/12 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="MDB_jnt">
      <CRDSYS_OBJECT_1.MB POS="0 #DOOR_OUT_Y+#MDB_GAP 0.3" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="MDB_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="MDB_jnt" V1="#MDB_SPEED"/>
  </SYSTEM.MODEL>
  <!-- the barrier's face centre to points 0.5 m inboard on the vehicle body and on the door -->
  <RESTRAINT.KELVIN NAME="SideCrush_kel" CHAR="SideCrush_chr">
    <POINT_OBJECT_1.MB BODY="/MDB/MDB_bod"/>
    <POINT_OBJECT_2.MB BODY="/Vehicle/Vehicle_bod" POS="0 -0.5 0.3"/>
  </RESTRAINT.KELVIN>
  <RESTRAINT.KELVIN NAME="DoorCrush_kel" CHAR="DoorCrush_chr">
    <POINT_OBJECT_1.MB BODY="/MDB/MDB_bod"/>
    <POINT_OBJECT_2.MB BODY="/Vehicle/Door_bod" POS="0 -0.5 0.3"/>
  </RESTRAINT.KELVIN>

  <OUTPUT_RESTRAINT NAME="SideCrush_force" RESTRAINT="SideCrush_kel"/>
  <OUTPUT_RESTRAINT NAME="DoorCrush_force" RESTRAINT="DoorCrush_kel"/>
  <OUTPUT_BODY NAME="MDB_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/MDB/MDB_bod"/></OUTPUT_BODY>

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO>
