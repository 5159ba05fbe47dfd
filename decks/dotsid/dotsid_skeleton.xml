<?xml version="1.0" encoding="UTF-8"?>
<!--
  The DoTSID's multibody skeleton: bodies and joints 1 to 16 of system /DoTSID (dotsid-data.md
  section 2, thesis appendix F table F1), with their restraints and Kelvin elements; the rib
  cage assembly (bodies 17, 18) is dotsid_rib_cage.xml, included right after this file, so
  that the damper component test (decks/components/damper_component.xml) can strike the
  damper unit without the ribs on it. Included inside the SYSTEM.MODEL of the multibody dummy
  (dotsid_mb_dummy.xml) and of the hybrid dummy (dotsid_dummy.xml), after dotsid_defines.xml,
  and by the component tests (decks/components/). The bodies that carry FE parts in the hybrid
  dummy are COMPENSATE="ON": their MASS, CENTRE_OF_GRAVITY and INERTIA are the segment's,
  FE included (without FE parts the same body). docs/dotsid.md sections 1, 2 and 5.
-->
<MADYMO_INCLUDE RELEASE="R2021">

  <!-- ============================== orientations ============================== -->
  <ORIENTATION.SUCCESSIVE_ROT NAME="Torso_back_ori" AXIS_1="Y" R1="-#TORSO_BACK"/>
  <ORIENTATION.SUCCESSIVE_ROT NAME="Neck_bracket_ori" AXIS_1="Y" R1="#NECK_BRACKET"/>
  <!-- joint x axis along body y (REVO about y, TRAN along y) and along body z (REVO about z) -->
  <ORIENTATION.SUCCESSIVE_ROT NAME="Axis_y_ori" AXIS_1="Z" R1="pi/2"/>
  <ORIENTATION.SUCCESSIVE_ROT NAME="Axis_z_ori" AXIS_1="Y" R1="-pi/2"/>

  <!-- ================================= bodies ================================= -->
  <!-- 1 lower torso; frame origin at the H-point -->
  <BODY.RIGID ID="1" NAME="Pelvis_bod" COMPENSATE="ON" MASS="#PELVIS_M" CENTRE_OF_GRAVITY="#PELVIS_CG" INERTIA="#PELVIS_I 0 0 0"/>
  <!-- 2, 3 lumbar spine: half the mass each, both centres of gravity on the lumbar joint
       (joint 3), half the inertia each: together the table's segment -->
  <BODY.RIGID ID="2" NAME="Lumbar_low_bod" MASS="#LUMB_M/2" CENTRE_OF_GRAVITY="#LUMB_CGX 0 #LUMB_CGZ"
              INERTIA="#LUMB_IXX/2 #LUMB_IYY/2 #LUMB_IZZ/2 0 0 0"/>
  <BODY.RIGID ID="3" NAME="Lumbar_up_bod" MASS="#LUMB_M/2" CENTRE_OF_GRAVITY="0 0 0"
              INERTIA="#LUMB_IXX/2 #LUMB_IYY/2 #LUMB_IZZ/2 0 0 0"/>
  <!-- 4 thoracic spine (+ jacket and arm foam); origin on the thorax-lumbar adaptor axis -->
  <BODY.RIGID ID="4" NAME="Thorax_bod" COMPENSATE="ON" MASS="#TB_M" CENTRE_OF_GRAVITY="#TB_X 0 #TB_Z"
              INERTIA="#TB_IXX #TB_IYY #TB_IZZ 0 0 #TB_IXZ"/>
  <!-- 5 neck: origin on the neck bracket; 6 head: origin on the occipital pin -->
  <BODY.RIGID ID="5" NAME="Neck_bod" MASS="#NECK_M" CENTRE_OF_GRAVITY="0 0 #NECK_CGZ" INERTIA="#NECK_I 0 0 0"/>
  <BODY.RIGID ID="6" NAME="Head_bod" MASS="#HEAD_M" CENTRE_OF_GRAVITY="#HEAD_CG" INERTIA="#HEAD_I 0 0 0"/>
  <!-- 7, 8 femurs: origin on the hip joint centre -->
  <BODY.RIGID ID="7" NAME="Femur_L_bod" MASS="#FEMUR_M" CENTRE_OF_GRAVITY="#FEMUR_CGX #FEMUR_CGY #FEMUR_CGZ" INERTIA="#FEMUR_I 0 0 0"/>
  <BODY.RIGID ID="8" NAME="Femur_R_bod" MASS="#FEMUR_M" CENTRE_OF_GRAVITY="#FEMUR_CGX -#FEMUR_CGY #FEMUR_CGZ" INERTIA="#FEMUR_I 0 0 0"/>
  <!-- 9, 10 post knees: origin on the post-knee hinge -->
  <BODY.RIGID ID="9" NAME="PostKnee_L_bod" MASS="#PK_M" CENTRE_OF_GRAVITY="#PK_CG" INERTIA="#PK_I 0 0 0"/>
  <BODY.RIGID ID="10" NAME="PostKnee_R_bod" MASS="#PK_M" CENTRE_OF_GRAVITY="#PK_CG" INERTIA="#PK_I 0 0 0"/>
  <!-- 11, 12 tibias: origin on the knee pivot -->
  <BODY.RIGID ID="11" NAME="Tibia_L_bod" MASS="#TIBIA_M" CENTRE_OF_GRAVITY="#TIBIA_CG" INERTIA="#TIBIA_I 0 0 0"/>
  <BODY.RIGID ID="12" NAME="Tibia_R_bod" MASS="#TIBIA_M" CENTRE_OF_GRAVITY="#TIBIA_CG" INERTIA="#TIBIA_I 0 0 0"/>
  <!-- 13, 14 feet: origin on the ankle pivot -->
  <BODY.RIGID ID="13" NAME="Foot_L_bod" MASS="#FOOT_M" CENTRE_OF_GRAVITY="#FOOT_CG" INERTIA="#FOOT_I 0 0 0"/>
  <BODY.RIGID ID="14" NAME="Foot_R_bod" MASS="#FOOT_M" CENTRE_OF_GRAVITY="#FOOT_CG" INERTIA="#FOOT_I 0 0 0"/>
  <!-- 15 damper cylinder: origin on its spherical mount on the spine box -->
  <BODY.RIGID ID="15" NAME="Damper_bod" MASS="#DMP_M" CENTRE_OF_GRAVITY="0 #DMP_CGY 0"
              INERTIA="#DMP_IT #DMP_IA #DMP_IT 0 0 0"/>
  <!-- 16 damper rod end: origin on the clevis pin -->
  <BODY.RIGID ID="16" NAME="DamperRod_bod" MASS="#DMP_M" CENTRE_OF_GRAVITY="0 #ROD_CGY 0"
              INERTIA="#ROD_IT #ROD_IA #ROD_IT 0 0 0"/>

  <!-- ================================= joints ================================= -->
  <!-- 1 lower torso to the reference space: the H-point H_POINT_Z above the seat -->
  <JOINT.FREE ID="1" NAME="Pelvis_jnt">
    <CRDSYS_OBJECT_1.MB POS="0 0 #H_POINT_Z"/>
    <CRDSYS_OBJECT_2.MB BODY="Pelvis_bod"/>
  </JOINT.FREE>
  <!-- 2 lumbar spine base, locked to the pelvis (lumbar-pelvic adaptor) -->
  <JOINT.BRAC ID="2" NAME="Lumbar_low_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Pelvis_bod" POS="#LUMB_X 0 #LUMB_Z"/>
    <CRDSYS_OBJECT_2.MB BODY="Lumbar_low_bod"/>
  </JOINT.BRAC>
  <!-- 3 lumbar spine, FREE at the segment's centre of gravity, resisted by Lumbar_res -->
  <JOINT.FREE ID="3" NAME="Lumbar_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Lumbar_low_bod" POS="#LUMB_CGX 0 #LUMB_CGZ"/>
    <CRDSYS_OBJECT_2.MB BODY="Lumbar_up_bod"/>
  </JOINT.FREE>
  <!-- 4 thorax-lumbar adaptor, locked: the upper torso TORSO_BACK back about its y axis -->
  <JOINT.BRAC ID="4" NAME="Thorax_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Lumbar_up_bod" POS="-#LUMB_CGX 0 (#LUMB_L - #LUMB_CGZ)" ORIENT="Torso_back_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Thorax_bod"/>
  </JOINT.BRAC>
  <!-- 5 neck bracket (lower neck), 6 occipital pin (upper neck) -->
  <JOINT.SPHE ID="5" NAME="Neck_low_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Thorax_bod" POS="0 0 #TSPINE_L" ORIENT="Neck_bracket_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Neck_bod"/>
  </JOINT.SPHE>
  <JOINT.SPHE ID="6" NAME="Neck_up_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Neck_bod" POS="0 0 #NECK_L"/>
    <CRDSYS_OBJECT_2.MB BODY="Head_bod"/>
  </JOINT.SPHE>
  <!-- 7, 8 hips -->
  <JOINT.SPHE ID="7" NAME="Hip_L_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Pelvis_bod" POS="0 #HIP_Y 0"/>
    <CRDSYS_OBJECT_2.MB BODY="Femur_L_bod"/>
  </JOINT.SPHE>
  <JOINT.SPHE ID="8" NAME="Hip_R_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Pelvis_bod" POS="0 -#HIP_Y 0"/>
    <CRDSYS_OBJECT_2.MB BODY="Femur_R_bod"/>
  </JOINT.SPHE>
  <!-- 9, 10 post-knee hinges, about the femur's z axis (the post knee swings in and out) -->
  <JOINT.REVO ID="9" NAME="PostKnee_L_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Femur_L_bod" POS="#PK_X 0 0" ORIENT="Axis_z_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="PostKnee_L_bod" ORIENT="Axis_z_ori"/>
  </JOINT.REVO>
  <JOINT.REVO ID="10" NAME="PostKnee_R_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Femur_R_bod" POS="#PK_X 0 0" ORIENT="Axis_z_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="PostKnee_R_bod" ORIENT="Axis_z_ori"/>
  </JOINT.REVO>
  <!-- 11, 12 knees, about y (positive: flexion, the foot goes back); knees at 90 degrees -->
  <JOINT.REVO ID="11" NAME="Knee_L_jnt">
    <CRDSYS_OBJECT_1.MB BODY="PostKnee_L_bod" POS="#KNEE_X_PK 0 0" ORIENT="Axis_y_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Tibia_L_bod" ORIENT="Axis_y_ori"/>
  </JOINT.REVO>
  <JOINT.REVO ID="12" NAME="Knee_R_jnt">
    <CRDSYS_OBJECT_1.MB BODY="PostKnee_R_bod" POS="#KNEE_X_PK 0 0" ORIENT="Axis_y_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Tibia_R_bod" ORIENT="Axis_y_ori"/>
  </JOINT.REVO>
  <!-- 13, 14 ankles, about y (positive: plantar flexion) -->
  <JOINT.REVO ID="13" NAME="Ankle_L_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Tibia_L_bod" POS="0 0 -#TIBIA_L" ORIENT="Axis_y_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Foot_L_bod" ORIENT="Axis_y_ori"/>
  </JOINT.REVO>
  <JOINT.REVO ID="14" NAME="Ankle_R_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Tibia_R_bod" POS="0 0 -#TIBIA_L" ORIENT="Axis_y_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Foot_R_bod" ORIENT="Axis_y_ori"/>
  </JOINT.REVO>
  <!-- 15 damper on the spine box (spherical mount) -->
  <JOINT.SPHE ID="15" NAME="Damper_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Thorax_bod" POS="#DMP_X #DMP_Y0 #Z_C"/>
    <CRDSYS_OBJECT_2.MB BODY="Damper_bod"/>
  </JOINT.SPHE>
  <!-- 16 damper stroke along y (D1 > 0: extension, the ribs move out; < 0: compression) -->
  <JOINT.TRAN ID="16" NAME="DamperRod_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Damper_bod" POS="0 #DMP_L 0" ORIENT="Axis_y_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="DamperRod_bod" ORIENT="Axis_y_ori"/>
  </JOINT.TRAN>

  <!-- =============================== positioning =============================== -->
  <INITIAL.JOINT_POS JOINT="Pelvis_jnt" D1="#POS_PELVIS_X" D2="#POS_PELVIS_Y" D3="#POS_PELVIS_Z"
                     R1="#POS_PELVIS_R1" R2="#POS_PELVIS_R2" R3="#POS_PELVIS_R3"/>
  <INITIAL.JOINT_VEL JOINT="Pelvis_jnt" V1="#VEL_PELVIS_V1" V2="#VEL_PELVIS_V2" V3="#VEL_PELVIS_V3"
                     V4="#VEL_PELVIS_V4" V5="#VEL_PELVIS_V5" V6="#VEL_PELVIS_V6"/>
  <INITIAL.JOINT_POS JOINT="Lumbar_jnt" R1="#POS_LUMBAR_LAT" R2="#POS_LUMBAR_FLEX"/>
  <INITIAL.JOINT_POS JOINT="Neck_low_jnt" R2="#POS_NECK_LOW_FLEX"/>
  <INITIAL.JOINT_POS JOINT="Neck_up_jnt" R2="#POS_NECK_UP_FLEX"/>
  <INITIAL.JOINT_POS JOINT="Hip_L_jnt" R2="#POS_HIP_FLEX_L"/>
  <INITIAL.JOINT_POS JOINT="Hip_R_jnt" R2="#POS_HIP_FLEX_R"/>
  <INITIAL.JOINT_POS JOINT="Knee_L_jnt" R1="#POS_KNEE_FLEX_L"/>
  <INITIAL.JOINT_POS JOINT="Knee_R_jnt" R1="#POS_KNEE_FLEX_R"/>
  <INITIAL.JOINT_POS JOINT="Ankle_L_jnt" R1="#POS_ANKLE_L"/>
  <INITIAL.JOINT_POS JOINT="Ankle_R_jnt" R1="#POS_ANKLE_R"/>
  <INITIAL.JOINT_POS JOINT="DamperRod_jnt" D1="#POS_DAMPER"/>

  <!-- ==================== load functions (load against deflection) ====================
       Deflections m or rad, loads N or N m; positive load resists positive deflection.
       Each function continues its first and last segment outside the table. -->
  <!-- lumbar spine (six-degree-of-freedom restraint on Lumbar_jnt) -->
  <FUNCTION.XY NAME="Lumbar_shear_fun" DESCRIPTION="D1, D2 shear: 5e4 N/m, stiffening to 2e5 N/m">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.020  -2750
       -0.010   -750
       -0.005   -250
        0          0
        0.005    250
        0.010    750
        0.020   2750
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Lumbar_axial_fun" DESCRIPTION="D3 rubber column: 2e5 N/m in compression, stiffening; unloads to the cable pretension in tension">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.020  -8000
       -0.010  -2500
       -0.005  -1000
        0          0
        0.005   1000
        0.020   1000
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Lumbar_bend_fun" DESCRIPTION="R1 lateral, R2 flexion/extension: 300 N m/rad, stiffening from 0.4 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.8  -700
       -0.6  -300
       -0.4  -150
       -0.2   -60
        0       0
        0.2    60
        0.4   150
        0.6   300
        0.8   700
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Lumbar_tors_fun" DESCRIPTION="R3 torsion: 50 N m/rad, stiffening from 0.4 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.8  -160
       -0.6   -60
       -0.4   -25
        0       0
        0.4    25
        0.6    60
        0.8   160
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- lumbar spine cable: pretensioned (about 1 kN), 1e6 N/m; slack below -1 mm -->
  <FUNCTION.XY NAME="Lumbar_cable_fun" DESCRIPTION="spine cable force change against elongation">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.010  -1000
       -0.001  -1000
        0          0
        0.010  10000
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- neck: two spherical joints in series, each twice the whole neck's stiffness -->
  <FUNCTION.XY NAME="Neck_flex_fun" DESCRIPTION="R2 per joint: flexion (+) 160, extension (-) 80 N m/rad, stops from 0.55 / 0.6 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.8   -170
       -0.6    -60
       -0.3    -24
        0        0
        0.3     48
        0.55   110
        0.7    230
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Neck_lat_fun" DESCRIPTION="R1 per joint: lateral bending 120 N m/rad, stops from 0.55 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.7   -190
       -0.55   -85
       -0.3    -36
        0        0
        0.3     36
        0.55    85
        0.7    190
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Neck_tors_fun" DESCRIPTION="R3 per joint: torsion 30 N m/rad, stops from 0.6 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.8   -70
       -0.6   -25
       -0.3    -9
        0       0
        0.3     9
        0.6    25
        0.8    70
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- hips: 60 N m/rad inside the range of motion (a 1 g joint), 2000 N m/rad stops -->
  <FUNCTION.XY NAME="Hip_flex_fun" DESCRIPTION="R2: knee up (-) to -0.35 rad, knee down (+) to 1.0 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.60  -521
       -0.35   -21
        0        0
        1.00    60
        1.30   660
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Hip_abd_fun" DESCRIPTION="R1 abduction/adduction and R3 rotation: range +-0.3 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.5  -418
       -0.3   -18
        0       0
        0.3    18
        0.5   418
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="PostKnee_fun" DESCRIPTION="post-knee hinge: 500 N m/rad, stops 5000 N m/rad from 0.1 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.2  -550
       -0.1   -50
        0       0
        0.1    50
        0.2   550
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- knees and ankles: a 20 N m/rad joint spring everywhere, and range-of-motion stops
       (RESTRAINT.JOINT_STOP) that add 980 N m/rad beyond the range: 1000 N m/rad in all
       outside it, the same law as one characteristic with steep ends, the range now a number
       of its own (MIN, MAX) -->
  <FUNCTION.XY NAME="Knee_fun" DESCRIPTION="knee spring: 20 N m/rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -1   -20
        1    20
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Ankle_fun" DESCRIPTION="ankle spring: 20 N m/rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -1   -20
        1    20
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Leg_stop_fun" DESCRIPTION="knee and ankle stops: 980 N m/rad on the penetration beyond the range">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -1   -980
        1    980
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- thorax: what the (FE) leather hinge and rib bands do in the hybrid model -->
  <FUNCTION.XY NAME="Damper_rot_fun" DESCRIPTION="damper mount rotations: 1000 N m/rad, 2000 beyond 0.1 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.3  -500
       -0.1  -100
        0       0
        0.1   100
        0.3   500
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- rib damper: parallel coil spring with end stops (compression stroke 50 mm,
       extension 10 mm), and a degressive hydraulic damping force -->
  <FUNCTION.XY NAME="Damper_spring_fun" DESCRIPTION="force against elongation (tension +): 5e3 N/m, stops 2e5 then 1e6 N/m">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.070  -16250
       -0.060   -6250
       -0.055   -1250
       -0.050    -250
        0           0
        0.010      50
        0.015    5050
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Damper_damp_fun" DESCRIPTION="damping force against elongation rate (m/s)">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -8  -3200
       -5  -2500
       -3  -1800
       -1   -800
        0      0
        1    800
        3   1800
        5   2500
        8   3200
    ]]></TABLE>
  </FUNCTION.XY>

  <!-- ============================ characteristics ============================ -->
  <CHARACTERISTIC.LOAD NAME="Lumbar_shear_chr" LOAD_FUNC="Lumbar_shear_fun" DAMP_COEF="300"/>
  <CHARACTERISTIC.LOAD NAME="Lumbar_axial_chr" LOAD_FUNC="Lumbar_axial_fun" DAMP_COEF="500"/>
  <CHARACTERISTIC.LOAD NAME="Lumbar_bend_chr" LOAD_FUNC="Lumbar_bend_fun" DAMP_COEF="5"/>
  <CHARACTERISTIC.LOAD NAME="Lumbar_tors_chr" LOAD_FUNC="Lumbar_tors_fun" DAMP_COEF="1"/>
  <CHARACTERISTIC.LOAD NAME="Lumbar_cable_chr" LOAD_FUNC="Lumbar_cable_fun"/>
  <CHARACTERISTIC.LOAD NAME="Neck_flex_chr" LOAD_FUNC="Neck_flex_fun" DAMP_COEF="0.5"/>
  <CHARACTERISTIC.LOAD NAME="Neck_lat_chr" LOAD_FUNC="Neck_lat_fun" DAMP_COEF="0.5"/>
  <CHARACTERISTIC.LOAD NAME="Neck_tors_chr" LOAD_FUNC="Neck_tors_fun" DAMP_COEF="0.2"/>
  <CHARACTERISTIC.LOAD NAME="Hip_flex_chr" LOAD_FUNC="Hip_flex_fun" DAMP_COEF="2"/>
  <CHARACTERISTIC.LOAD NAME="Hip_abd_chr" LOAD_FUNC="Hip_abd_fun" DAMP_COEF="2"/>
  <CHARACTERISTIC.LOAD NAME="PostKnee_chr" LOAD_FUNC="PostKnee_fun" DAMP_COEF="2"/>
  <CHARACTERISTIC.LOAD NAME="Knee_chr" LOAD_FUNC="Knee_fun" DAMP_COEF="1"/>
  <CHARACTERISTIC.LOAD NAME="Ankle_chr" LOAD_FUNC="Ankle_fun" DAMP_COEF="0.5"/>
  <CHARACTERISTIC.LOAD NAME="Leg_stop_chr" LOAD_FUNC="Leg_stop_fun"/>
  <CHARACTERISTIC.LOAD NAME="Damper_rot_chr" LOAD_FUNC="Damper_rot_fun" DAMP_COEF="5"/>
  <CHARACTERISTIC.LOAD NAME="Damper_chr" LOAD_FUNC="Damper_spring_fun" DAMP_VEL_FUNC="Damper_damp_fun"/>

  <!-- ============================== restraints ============================== -->
  <!-- lumbar spine: shear, compression/tension, bending and torsion at joint 3. The column
       is round: shear acts on the resultant of D1 and D2, bending on the resultant of R1
       and R2 (COUPLING_DOF), so a diagonal load meets the same stiffness. -->
  <RESTRAINT.SIX_DOF NAME="Lumbar_res" JOINT="Lumbar_jnt">
    <COMP_SIX_DOF DOF_TYPE="D1" COUPLING_DOF="D2" CHAR="Lumbar_shear_chr"/>
    <COMP_SIX_DOF DOF_TYPE="D3" CHAR="Lumbar_axial_chr"/>
    <COMP_SIX_DOF DOF_TYPE="R1" COUPLING_DOF="R2" CHAR="Lumbar_bend_chr"/>
    <COMP_SIX_DOF DOF_TYPE="R3" CHAR="Lumbar_tors_chr"/>
  </RESTRAINT.SIX_DOF>
  <!-- lumbar spine cable, joint 2 to joint 4 -->
  <RESTRAINT.KELVIN NAME="Lumbar_cable_kel" CHAR="Lumbar_cable_chr" DAMP_COEF="200" LENGTH_0="#CABLE_L0">
    <POINT_OBJECT_1.MB BODY="Lumbar_low_bod" POS="0 0 0"/>
    <POINT_OBJECT_2.MB BODY="Thorax_bod" POS="0 0 0"/>
  </RESTRAINT.KELVIN>
  <!-- neck: lower (neck bracket) and upper (occipital pin) spherical joints -->
  <RESTRAINT.JOINT NAME="Neck_low_res" JOINT="Neck_low_jnt" Q1_CHAR="Neck_lat_chr" Q2_CHAR="Neck_flex_chr" Q3_CHAR="Neck_tors_chr"/>
  <RESTRAINT.JOINT NAME="Neck_up_res" JOINT="Neck_up_jnt" Q1_CHAR="Neck_lat_chr" Q2_CHAR="Neck_flex_chr" Q3_CHAR="Neck_tors_chr"/>
  <!-- legs -->
  <RESTRAINT.JOINT NAME="Hip_L_res" JOINT="Hip_L_jnt" Q1_CHAR="Hip_abd_chr" Q2_CHAR="Hip_flex_chr" Q3_CHAR="Hip_abd_chr"/>
  <RESTRAINT.JOINT NAME="Hip_R_res" JOINT="Hip_R_jnt" Q1_CHAR="Hip_abd_chr" Q2_CHAR="Hip_flex_chr" Q3_CHAR="Hip_abd_chr"/>
  <RESTRAINT.JOINT NAME="PostKnee_L_res" JOINT="PostKnee_L_jnt" Q1_CHAR="PostKnee_chr"/>
  <RESTRAINT.JOINT NAME="PostKnee_R_res" JOINT="PostKnee_R_jnt" Q1_CHAR="PostKnee_chr"/>
  <RESTRAINT.JOINT NAME="Knee_L_res" JOINT="Knee_L_jnt" Q1_CHAR="Knee_chr"/>
  <RESTRAINT.JOINT NAME="Knee_R_res" JOINT="Knee_R_jnt" Q1_CHAR="Knee_chr"/>
  <RESTRAINT.JOINT NAME="Ankle_L_res" JOINT="Ankle_L_jnt" Q1_CHAR="Ankle_chr"/>
  <RESTRAINT.JOINT NAME="Ankle_R_res" JOINT="Ankle_R_jnt" Q1_CHAR="Ankle_chr"/>
  <!-- ranges of motion: knee from -1.4 rad (leg straight) to +0.6 rad (foot back), ankle +-0.35 rad (Hybrid II, +-20 deg) -->
  <RESTRAINT.JOINT_STOP NAME="Knee_L_stop" JOINT="Knee_L_jnt" DOF="R1" MIN="-1.4" MAX="0.6" CHAR="Leg_stop_chr"/>
  <RESTRAINT.JOINT_STOP NAME="Knee_R_stop" JOINT="Knee_R_jnt" DOF="R1" MIN="-1.4" MAX="0.6" CHAR="Leg_stop_chr"/>
  <RESTRAINT.JOINT_STOP NAME="Ankle_L_stop" JOINT="Ankle_L_jnt" DOF="R1" MIN="-0.35" MAX="0.35" CHAR="Leg_stop_chr"/>
  <RESTRAINT.JOINT_STOP NAME="Ankle_R_stop" JOINT="Ankle_R_jnt" DOF="R1" MIN="-0.35" MAX="0.35" CHAR="Leg_stop_chr"/>
  <!-- thorax: damper mount rotations (the ribs' and the sternum's: dotsid_rib_cage.xml) -->
  <RESTRAINT.JOINT NAME="Damper_res" JOINT="Damper_jnt" Q1_CHAR="Damper_rot_chr" Q2_CHAR="Damper_rot_chr" Q3_CHAR="Damper_rot_chr"/>
  <!-- rib damper unit: spring and damper in parallel along the stroke, mount to clevis pin -->
  <RESTRAINT.KELVIN NAME="Damper_kel" CHAR="Damper_chr" LENGTH_0="#DAMPER_L0">
    <POINT_OBJECT_1.MB BODY="Damper_bod" POS="0 0 0"/>
    <POINT_OBJECT_2.MB BODY="DamperRod_bod" POS="0 0 0"/>
  </RESTRAINT.KELVIN>

</MADYMO_INCLUDE>
