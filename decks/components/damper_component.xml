<?xml version="1.0" encoding="UTF-8"?>
<!--
  Damper component test (thesis table 4.1 test 05, dotsid-data.md section 2 rows 15 and 16): the
  rib damper unit struck along its axis by a 4.7 kg impactor. Included by damper_31.xml,
  damper_45.xml and damper_65.xml, which define the speed (DAMPER_IMPACT_SPEED) first.
  docs/drafts/components.md (to become docs/dotsid.md section 12).

  What it simplifies, and why:
  - The damper unit is the skeleton's own: Damper_bod on its spherical mount (Damper_jnt) on the
    thoracic spine, DamperRod_bod on the translational joint DamperRod_jnt, and the Kelvin
    element Damper_kel between them (dotsid_skeleton.xml). The rib cage (dotsid_rib_cage.xml) is
    left out: in the test the damper is struck on its own, and the 11 kg of ribs on the clevis
    would make it 17 times the rod end's 0.69 kg. The thesis calibrated this Kelvin element on
    this test (3.3.4) and prints no result of it.
  - The thoracic spine is held in its reference position (the damper cylinder's fixture): the
    pelvis and lumbar joints locked at the deck's root (INITIAL.JOINT_STATUS LOCK; the lumbar
    restraint Lumbar_res then does nothing, and the check says so). The damper's spherical
    mount stays free on its restraint: the blow is along the damper axis and loads no moment
    about it. Neck, head and legs ride on the held spine and take no load.
  - No gravity: the test measures the stroke and a few kN along a horizontal axis; the 0.7 kg
    rod end's weight (7 N, on the translational joint's constraint) changes nothing, and the
    skeleton's restraints are unloaded only in the reference position, so gravity would start
    the unused neck and legs sagging.
  - The impactor is a rigid body on a frictionless translational joint along the damper axis
    (-y, the direction of a lateral impact), its steel face a 50 mm disc (SURFACE.CYLINDER);
    the rod end's clevis eye a sphere of 10 mm radius on the clevis pin (SURFACE.ELLIPSOID). The
    test's face and clevis are not described: the contact is stiff (2e7 N/m, 0.15 mm at 3 kN)
    and unloads ten times steeper (HYS_MODEL 2), a blow of restitution about 0.3: the face
    bounces on the rod end at about 1 kHz for some 15 ms while the damper brakes it, and from
    the first bounces on impactor and rod end share the momentum as one mass would (the stroke
    is a one-mass integration's after a plastic blow, to 0.3 %). The face starts 1 mm from the
    clevis eye.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <INCLUDE FILE="../dotsid/dotsid_defines.xml"/>

  <GROUP_DEFINE NAME="Damper test">
    <DEFINE VAR_NAME="DAMPER_IMPACTOR_M" VALUE="4.7" DESCRIPTION="impactor mass, kg (thesis table 4.1)"/>
    <DEFINE VAR_NAME="DAMPER_GAP" VALUE="0.001" DESCRIPTION="face to clevis eye at the start, m"/>
    <DEFINE VAR_NAME="CLEVIS_R" VALUE="0.010" DESCRIPTION="clevis eye radius, m"/>
    <!-- the clevis pin in the seat frame: on the damper axis (dotsid_defines.xml), DMP_L out from
         the damper's mount -->
    <DEFINE VAR_NAME="CLEVIS_Y" VALUE="#DMP_Y0 + #DMP_L"/>
  </GROUP_DEFINE>

  <!-- steel face on the clevis eye: 2e7 N/m, unloading at 2e8 N/m -->
  <FUNCTION.XY NAME="Face_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0      0
        0.001  2.0e4
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Face_chr" CONTACT_MODEL="FORCE" LOAD_FUNC="Face_fun" HYS_MODEL="2" HYS_SLOPE="2e8"/>

  <SYSTEM.MODEL ID="1" NAME="DoTSID" DESCRIPTION="the DoTSID skeleton without its rib cage: the damper unit on the held thoracic spine">
    <INCLUDE FILE="../dotsid/dotsid_skeleton.xml"/>
    <!-- the clevis eye on the rod end, centred on the clevis pin -->
    <SURFACE.ELLIPSOID NAME="ClevisEye_srf" SEMI_AXIS="#CLEVIS_R #CLEVIS_R #CLEVIS_R">
      <CRDSYS_OBJECT_1.MB BODY="DamperRod_bod"/>
    </SURFACE.ELLIPSOID>
  </SYSTEM.MODEL>

  <!-- the fixture: the thoracic spine held in its reference position -->
  <INITIAL.JOINT_STATUS JOINT="/DoTSID/Pelvis_jnt" STATUS="LOCK"/>
  <INITIAL.JOINT_STATUS JOINT="/DoTSID/Lumbar_jnt" STATUS="LOCK"/>

  <SYSTEM.MODEL ID="2" NAME="Impactor" DESCRIPTION="damper component impactor">
    <!-- joint x along -y: the direction of travel; the face DAMPER_GAP from the clevis eye on
         the damper axis -->
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <ORIENTATION.SUCCESSIVE_ROT NAME="Axis_y_ori" AXIS_1="Z" R1="pi/2"/>
    <BODY.RIGID ID="1" NAME="Impactor_bod" MASS="#DAMPER_IMPACTOR_M" CENTRE_OF_GRAVITY="0 0.10 0" INERTIA="0.02 0.005 0.02 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Impactor_jnt">
      <CRDSYS_OBJECT_1.MB POS="#DMP_AXIS_X (#CLEVIS_Y + #CLEVIS_R + #DAMPER_GAP) #DMP_AXIS_Z" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Impactor_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="Impactor_jnt" V1="#DAMPER_IMPACT_SPEED"/>
    <!-- the face: a 50 mm disc, 20 mm thick, its axis along y, its -y face at the body's origin -->
    <SURFACE.CYLINDER NAME="Face_srf" RADIUS="0.025" LENGTH="0.020">
      <CRDSYS_OBJECT_1.MB BODY="Impactor_bod" POS="0 0.010 0" ORIENT="Axis_y_ori"/>
    </SURFACE.CYLINDER>
  </SYSTEM.MODEL>

  <CONTACT.MB_MB NAME="Face_cnt" MASTER_SURFACE="/Impactor/Face_srf" SLAVE_SURFACE="/DoTSID/ClevisEye_srf">
    <CONTACT_FORCE.CHAR CHAR="Face_chr"/>
  </CONTACT.MB_MB>
  <!-- the face bounces on the rod end at about 1 kHz while the damper brakes it: the impactor's
       force and acceleration are read through CFC180, as a test's are -->
  <OUTPUT_CONTACT NAME="Face_force" CONTACT="Face_cnt" FILTER="CFC180"/>
  <OUTPUT_BODY NAME="Impactor_acc" SIGNAL_TYPE="LIN_ACC" FILTER="CFC180"><CRDSYS_OBJECT_1.MB BODY="/Impactor/Impactor_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Impactor_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Impactor/Impactor_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="RodEnd_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/DamperRod_bod"/></OUTPUT_BODY>
  <!-- the damper displacement (D1 < 0: compression) and the damper unit's force (ELONG VEL FORCE) -->
  <OUTPUT_JOINT_DOF NAME="Damper_stroke" JOINT="/DoTSID/DamperRod_jnt"/>
  <OUTPUT_RESTRAINT NAME="Damper_force" RESTRAINT="/DoTSID/Damper_kel"/>
  <OUTPUT_JOINT_DOF NAME="Damper_mount" JOINT="/DoTSID/Damper_jnt"/>
  <INJURY.PEAK NAME="Impactor_peak_y" OUTPUT="Impactor_acc" COMPONENT="Y"/>
</MADYMO_INCLUDE>
