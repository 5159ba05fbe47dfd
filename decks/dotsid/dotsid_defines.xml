<?xml version="1.0" encoding="UTF-8"?>
<!--
  The DoTSID's numbers as DEFINEs: dimensions of the seated 50th percentile male, the segment
  table, the upper torso distribution, sensor positions and the positioning defaults. Included
  by the multibody dummy (dotsid_mb_dummy.xml) and the hybrid dummy (dotsid_dummy.xml) before
  their system. Every number, its source or the reason it was chosen: docs/dotsid.md.
-->
<MADYMO_INCLUDE RELEASE="R2021">

  <!-- ================================================================================
       Key dimensions of the seated 50th percentile male (docs/dotsid.md, section 3)
       ================================================================================ -->
  <GROUP_DEFINE NAME="Dimensions">
    <DEFINE VAR_NAME="SITTING_HEIGHT" VALUE="0.899" DESCRIPTION="erect sitting height, seat surface to vertex, m (DoTSID spec, thesis 2.1)"/>
    <DEFINE VAR_NAME="H_POINT_Z" VALUE="0.086" DESCRIPTION="H-point above the seat surface, m (Hybrid III / II 50th seated spec, 3.4 in)"/>
    <DEFINE VAR_NAME="HIP_Y" VALUE="0.0825" DESCRIPTION="hip joint centre lateral of the mid-plane, m (165 mm between hip centres, 50th male)"/>
    <DEFINE VAR_NAME="LUMB_X" VALUE="-0.030" DESCRIPTION="pelvis-lumbar interface behind the H-point, m (chosen)"/>
    <DEFINE VAR_NAME="LUMB_Z" VALUE="0.090" DESCRIPTION="pelvis-lumbar interface above the H-point, m (chosen)"/>
    <DEFINE VAR_NAME="LUMB_L" VALUE="2*#LUMB_CGZ" DESCRIPTION="lumbar column length, m: its centre of gravity (table 2.4) at mid-length"/>
    <DEFINE VAR_NAME="NECK_L" VALUE="2*#NECK_CGZ" DESCRIPTION="neck length neck bracket to occipital pin, m: centre of gravity (table 2.8) at mid-length"/>
    <DEFINE VAR_NAME="HEAD_TOP" VALUE="0.155" DESCRIPTION="occipital pin to vertex, m (50th male: vertex-tragion 0.13 + pin 0.025 below the tragion)"/>
    <DEFINE VAR_NAME="TORSO_BACK" VALUE="5*pi/180" DESCRIPTION="upper torso rotated back about the thorax-lumbar adaptor axis, rad (thesis 3.1.1, 3.3.4)"/>
    <DEFINE VAR_NAME="NECK_BRACKET" VALUE="0" DESCRIPTION="neck bracket pitch forward of the thoracic spine, rad (not given; 0: the neck follows the torso)"/>
    <!-- Thoracic spine length, lumbar top to neck bracket: what makes the vertex SITTING_HEIGHT
         above the seat in the reference position (the upper chain is tilted by TORSO_BACK). -->
    <DEFINE VAR_NAME="TSPINE_L" VALUE="(#SITTING_HEIGHT - #H_POINT_Z - #LUMB_Z - #LUMB_L)/cos(#TORSO_BACK) - #NECK_L - #HEAD_TOP"
            DESCRIPTION="thoracic spine length, m (from the sitting height)"/>
    <DEFINE VAR_NAME="FEMUR_L" VALUE="0.432" DESCRIPTION="hip centre to knee pivot, m (SAE J826 50th percentile thigh segment)"/>
    <DEFINE VAR_NAME="KNEE_X_PK" VALUE="0.065" DESCRIPTION="post-knee hinge to knee pivot, m (chosen: just ahead of the post-knee centre of gravity 0.0573)"/>
    <DEFINE VAR_NAME="PK_X" VALUE="#FEMUR_L - #KNEE_X_PK" DESCRIPTION="hip centre to post-knee hinge, m"/>
    <DEFINE VAR_NAME="TIBIA_L" VALUE="0.417" DESCRIPTION="knee pivot to ankle pivot, m (SAE J826 50th percentile lower leg segment)"/>
    <!-- Thorax (thoracic spine body frame: origin on the thorax-lumbar adaptor axis) -->
    <DEFINE VAR_NAME="DMP_X" VALUE="0.0" DESCRIPTION="damper axis, x in the thoracic spine frame, m (chosen)"/>
    <DEFINE VAR_NAME="DMP_Y0" VALUE="0.040" DESCRIPTION="damper mount on the spine box, y, m (spine box half width)"/>
    <DEFINE VAR_NAME="DMP_L" VALUE="0.110" DESCRIPTION="damper mount to the rib clevis pin, m (clevis at y = 0.15: rib cage half width)"/>
    <DEFINE VAR_NAME="ST_X" VALUE="0.160" DESCRIPTION="sternum ballast, x in the thoracic spine frame, m (front of the rib cage)"/>
    <DEFINE VAR_NAME="AS_X" VALUE="0.100" DESCRIPTION="anti-sag spring on the shoulder plate, x, m"/>
    <DEFINE VAR_NAME="AS_DZ" VALUE="0.030" DESCRIPTION="anti-sag spring on the shoulder plate, below the neck bracket, m"/>
    <DEFINE VAR_NAME="AS_ST_Z" VALUE="0.075" DESCRIPTION="anti-sag spring on the sternum, above the sternum centre, m"/>
    <!-- Unloaded lengths of the Kelvin elements: their lengths in the reference position, so
         that they are measured from it like the joint restraints (a positioned dummy,
         POS_* below, starts with these springs loaded, not re-zeroed). -->
    <DEFINE VAR_NAME="CABLE_L0" VALUE="#LUMB_L" DESCRIPTION="lumbar cable, joint 2 to joint 4, m"/>
    <DEFINE VAR_NAME="DAMPER_L0" VALUE="#DMP_L" DESCRIPTION="damper unit, mount to clevis pin, m"/>
    <DEFINE VAR_NAME="ANTISAG_L0" VALUE="sqrt((#AS_X - #ST_X)^2 + (#TSPINE_L - #AS_DZ - #Z_C - #AS_ST_Z)^2)" DESCRIPTION="anti-sag spring, m"/>
  </GROUP_DEFINE>

  <!-- ================================================================================
       Segment mass properties: dotsid-data.md section 1 (mass kg, CoG m, principal
       moments kg m^2 about the CoG, body axes)
       ================================================================================ -->
  <GROUP_DEFINE NAME="Segment table">
    <DEFINE VAR_NAME="PELVIS_M" VALUE="13.845"/>
    <DEFINE VAR_NAME="PELVIS_CG" VALUE="-0.0066 0.0000 0.0141"/>
    <DEFINE VAR_NAME="PELVIS_I" VALUE="0.1442 0.2059 0.2610"/>
    <DEFINE VAR_NAME="LUMB_M" VALUE="1.400"/>
    <DEFINE VAR_NAME="LUMB_CGX" VALUE="-0.0024"/>
    <DEFINE VAR_NAME="LUMB_CGZ" VALUE="0.0643"/>
    <DEFINE VAR_NAME="LUMB_IXX" VALUE="0.0042"/>
    <DEFINE VAR_NAME="LUMB_IYY" VALUE="0.0040"/>
    <DEFINE VAR_NAME="LUMB_IZZ" VALUE="0.0009"/>
    <DEFINE VAR_NAME="UT_M" VALUE="29.600" DESCRIPTION="upper torso, whole segment"/>
    <DEFINE VAR_NAME="UT_CGX" VALUE="0.0269"/>
    <DEFINE VAR_NAME="UT_CGZ" VALUE="0.1353"/>
    <DEFINE VAR_NAME="UT_IZZ" VALUE="0.3512" DESCRIPTION="Ixx, Iyy not legible in the source"/>
    <DEFINE VAR_NAME="TS_M" VALUE="10.440" DESCRIPTION="thoracic spine"/>
    <DEFINE VAR_NAME="TS_CGX" VALUE="-0.0291"/>
    <DEFINE VAR_NAME="TS_CGZ" VALUE="0.1455"/>
    <DEFINE VAR_NAME="TS_IXX" VALUE="0.0761"/>
    <DEFINE VAR_NAME="TS_IYY" VALUE="0.0820"/>
    <DEFINE VAR_NAME="TS_IZZ" VALUE="0.0198"/>
    <DEFINE VAR_NAME="RC_M" VALUE="12.530" DESCRIPTION="rib cage assembly"/>
    <DEFINE VAR_NAME="RC_CGX" VALUE="0.0808" DESCRIPTION="source garbled (&quot;0808&quot;): read as 0.0808, consistent with the whole segment"/>
    <DEFINE VAR_NAME="RC_IXX" VALUE="0.1479"/>
    <DEFINE VAR_NAME="RC_IYY" VALUE="0.0847"/>
    <DEFINE VAR_NAME="RC_IZZ" VALUE="0.1799"/>
    <DEFINE VAR_NAME="DU_M" VALUE="1.387" DESCRIPTION="damper unit"/>
    <DEFINE VAR_NAME="JA_M_TABLE" VALUE="5.375 + 0.150" DESCRIPTION="jacket + arm foam as listed (the sub-rows sum to 29.882, not 29.600)"/>
    <DEFINE VAR_NAME="NECK_M" VALUE="0.870"/>
    <DEFINE VAR_NAME="NECK_CGZ" VALUE="0.0606"/>
    <DEFINE VAR_NAME="NECK_I" VALUE="0.0020 0.0021 0.0006"/>
    <DEFINE VAR_NAME="HEAD_M" VALUE="4.180"/>
    <DEFINE VAR_NAME="HEAD_CG" VALUE="0.0118 0.0000 0.0310"/>
    <DEFINE VAR_NAME="HEAD_I" VALUE="0.0245 0.0294 0.0188"/>
    <DEFINE VAR_NAME="FEMUR_M" VALUE="9.550"/>
    <DEFINE VAR_NAME="FEMUR_CGX" VALUE="0.2010"/>
    <DEFINE VAR_NAME="FEMUR_CGY" VALUE="0.0135" DESCRIPTION="left; the right femur has -0.0135"/>
    <DEFINE VAR_NAME="FEMUR_CGZ" VALUE="0.0031"/>
    <DEFINE VAR_NAME="FEMUR_I" VALUE="0.0125 0.1355 0.1383"/>
    <DEFINE VAR_NAME="PK_M" VALUE="2.660"/>
    <DEFINE VAR_NAME="PK_CG" VALUE="0.0573 0.0000 0.0137"/>
    <DEFINE VAR_NAME="PK_I" VALUE="0.0027 0.0091 0.0090"/>
    <DEFINE VAR_NAME="TIBIA_M" VALUE="3.180"/>
    <DEFINE VAR_NAME="TIBIA_CG" VALUE="0.0185 0.0000 -0.2056"/>
    <DEFINE VAR_NAME="TIBIA_I" VALUE="0.0661 0.0642 0.0027"/>
    <DEFINE VAR_NAME="FOOT_M" VALUE="1.240"/>
    <DEFINE VAR_NAME="FOOT_CG" VALUE="0.0543 0.0000 -0.0461"/>
    <DEFINE VAR_NAME="FOOT_I" VALUE="0.0009 0.0057 0.0055"/>
  </GROUP_DEFINE>

  <!-- ================================================================================
       Upper torso: the whole segment (29.600 kg) split over five bodies
       (docs/dotsid.md section 2.2). All positions in the thoracic spine body frame.
       - damper unit 1.387 kg: half on Damper_bod, half on DamperRod_bod;
       - rib cage 12.530 kg: sternum ballast ST_M on Sternum_bod, the rest on Ribs_L_bod,
         the pair reproducing the rib cage table (mass, CoG, inertia) exactly;
       - jacket + arm foam: the remainder 29.600 - 10.440 - 12.530 - 1.387 = 5.243 kg
         (listed 5.525 kg: the 0.282 kg excess of the sub-rows is taken off the jacket,
         whose thickness varies by 50 % between makers, thesis 2.1.3), carried by the
         thoracic spine body;
       - rib cage, jacket and damper axis share one height Z_C, and the jacket's x and Izz
         are solved so that the five bodies reproduce the whole segment's CoG x, z and Izz.
       ================================================================================ -->
  <GROUP_DEFINE NAME="Upper torso distribution">
    <DEFINE VAR_NAME="JA_M" VALUE="#UT_M - #TS_M - #RC_M - #DU_M" DESCRIPTION="jacket + arm foam carried by the thoracic spine body"/>
    <DEFINE VAR_NAME="Z_C" VALUE="(#UT_M*#UT_CGZ - #TS_M*#TS_CGZ)/(#UT_M - #TS_M)" DESCRIPTION="common height of rib cage, jacket and damper axis"/>
    <DEFINE VAR_NAME="JA_X" VALUE="(#UT_M*#UT_CGX - #TS_M*#TS_CGX - #RC_M*#RC_CGX - #DU_M*#DMP_X)/#JA_M" DESCRIPTION="jacket CoG x"/>
    <!-- damper unit: two cylinders along y -->
    <DEFINE VAR_NAME="DMP_M" VALUE="#DU_M/2"/>
    <DEFINE VAR_NAME="DMP_CGY" VALUE="0.035" DESCRIPTION="damper cylinder CoG from its mount, along y"/>
    <DEFINE VAR_NAME="ROD_CGY" VALUE="-0.035" DESCRIPTION="rod end CoG from the clevis pin, along y"/>
    <DEFINE VAR_NAME="DMP_IT" VALUE="#DMP_M*(3*0.020^2 + 0.070^2)/12" DESCRIPTION="cylinder r 20 mm, 70 mm long: transverse"/>
    <DEFINE VAR_NAME="DMP_IA" VALUE="#DMP_M*0.020^2/2" DESCRIPTION="axial"/>
    <DEFINE VAR_NAME="ROD_IT" VALUE="#DMP_M*(3*0.008^2 + 0.070^2)/12" DESCRIPTION="rod and clevis r 8 mm, 70 mm long"/>
    <DEFINE VAR_NAME="ROD_IA" VALUE="#DMP_M*0.008^2/2"/>
    <!-- sternum ballast: a steel block 30 x 120 x 160 mm (x y z) -->
    <DEFINE VAR_NAME="ST_M" VALUE="1.5" DESCRIPTION="sternum ballast mass, kg (chosen)"/>
    <DEFINE VAR_NAME="ST_IXX" VALUE="#ST_M*(0.120^2 + 0.160^2)/12"/>
    <DEFINE VAR_NAME="ST_IYY" VALUE="#ST_M*(0.030^2 + 0.160^2)/12"/>
    <DEFINE VAR_NAME="ST_IZZ" VALUE="#ST_M*(0.030^2 + 0.120^2)/12"/>
    <!-- left side ribs: the rib cage less the sternum ballast -->
    <DEFINE VAR_NAME="RB_M" VALUE="#RC_M - #ST_M"/>
    <DEFINE VAR_NAME="RB_X" VALUE="(#RC_M*#RC_CGX - #ST_M*#ST_X)/#RB_M" DESCRIPTION="CoG x (thoracic spine frame)"/>
    <DEFINE VAR_NAME="RB_IXX" VALUE="#RC_IXX - #ST_IXX"/>
    <DEFINE VAR_NAME="RB_IYY" VALUE="#RC_IYY - #ST_IYY - #ST_M*(#ST_X - #RC_CGX)^2 - #RB_M*(#RB_X - #RC_CGX)^2"/>
    <DEFINE VAR_NAME="RB_IZZ" VALUE="#RC_IZZ - #ST_IZZ - #ST_M*(#ST_X - #RC_CGX)^2 - #RB_M*(#RB_X - #RC_CGX)^2"/>
    <!-- jacket + arm foam: a thin elliptical shell, semi-axes 0.17 (y) x 0.125 (x), 0.35 high,
         for Ixx and Iyy; Izz solved from the whole segment's Izz (about its own CoG, whose
         y is shifted to the left by the damper unit). -->
    <DEFINE VAR_NAME="JA_IXX" VALUE="#JA_M*(0.17^2/2 + 0.35^2/12)"/>
    <DEFINE VAR_NAME="JA_IYY" VALUE="#JA_M*(0.125^2/2 + 0.35^2/12)"/>
    <DEFINE VAR_NAME="DMP_YC" VALUE="#DMP_Y0 + #DMP_CGY" DESCRIPTION="damper cylinder CoG y"/>
    <DEFINE VAR_NAME="ROD_YC" VALUE="#DMP_Y0 + #DMP_L + #ROD_CGY" DESCRIPTION="rod end CoG y"/>
    <DEFINE VAR_NAME="UT_CGY" VALUE="#DMP_M*(#DMP_YC + #ROD_YC)/#UT_M" DESCRIPTION="resulting whole-segment CoG y"/>
    <DEFINE VAR_NAME="JA_IZZ" VALUE="#UT_IZZ + #UT_M*#UT_CGY^2
        - (#TS_IZZ + #TS_M*(#TS_CGX - #UT_CGX)^2)
        - (#RC_IZZ + #RC_M*(#RC_CGX - #UT_CGX)^2)
        - #DMP_IT - #ROD_IT - #DMP_M*((#DMP_X - #UT_CGX)^2 + #DMP_YC^2) - #DMP_M*((#DMP_X - #UT_CGX)^2 + #ROD_YC^2)
        - #JA_M*(#JA_X - #UT_CGX)^2"/>
    <!-- thoracic spine body = thoracic spine + jacket and arm foam -->
    <DEFINE VAR_NAME="TB_M" VALUE="#TS_M + #JA_M"/>
    <DEFINE VAR_NAME="TB_X" VALUE="(#TS_M*#TS_CGX + #JA_M*#JA_X)/#TB_M"/>
    <DEFINE VAR_NAME="TB_Z" VALUE="(#TS_M*#TS_CGZ + #JA_M*#Z_C)/#TB_M"/>
    <DEFINE VAR_NAME="TB_IXX" VALUE="#TS_IXX + #TS_M*(#TS_CGZ - #TB_Z)^2 + #JA_IXX + #JA_M*(#Z_C - #TB_Z)^2"/>
    <DEFINE VAR_NAME="TB_IYY" VALUE="#TS_IYY + #TS_M*((#TS_CGX - #TB_X)^2 + (#TS_CGZ - #TB_Z)^2) + #JA_IYY + #JA_M*((#JA_X - #TB_X)^2 + (#Z_C - #TB_Z)^2)"/>
    <DEFINE VAR_NAME="TB_IZZ" VALUE="#TS_IZZ + #TS_M*(#TS_CGX - #TB_X)^2 + #JA_IZZ + #JA_M*(#JA_X - #TB_X)^2"/>
    <DEFINE VAR_NAME="TB_IXZ" VALUE="-(#TS_M*(#TS_CGX - #TB_X)*(#TS_CGZ - #TB_Z) + #JA_M*(#JA_X - #TB_X)*(#Z_C - #TB_Z))" DESCRIPTION="product of inertia (tensor entry) of the offset parts"/>
  </GROUP_DEFINE>

  <!-- The damper axis (the thoracic spine frame's x = DMP_X, z = Z_C) in the seat frame, in the
       reference position: the thoracic spine's origin, the thorax-lumbar adaptor, at
       (LUMB_X, 0, H_POINT_Z + LUMB_Z + LUMB_L), the spine TORSO_BACK back about y (docs/dotsid.md
       sections 3 and 4); y is the spine frame's. Where the component tests aim
       (decks/components/damper_component.xml, thorax_component.xml). -->
  <GROUP_DEFINE NAME="Damper axis in the seat frame">
    <DEFINE VAR_NAME="DMP_AXIS_X" VALUE="#LUMB_X + #DMP_X*cos(#TORSO_BACK) - #Z_C*sin(#TORSO_BACK)"/>
    <DEFINE VAR_NAME="DMP_AXIS_Z" VALUE="#H_POINT_Z + #LUMB_Z + #LUMB_L + #DMP_X*sin(#TORSO_BACK) + #Z_C*cos(#TORSO_BACK)"/>
  </GROUP_DEFINE>

  <!-- Sensor positions (body frames), shared by the decks' OUTPUT_BODY elements -->
  <GROUP_DEFINE NAME="Sensor positions">
    <DEFINE VAR_NAME="RIB_ACC_DZ" VALUE="0.060" DESCRIPTION="upper / lower rib accelerometers above / below the damper clevis, m"/>
    <DEFINE VAR_NAME="RIB_UP_POS" VALUE="0 0 #RIB_ACC_DZ" DESCRIPTION="on Ribs_L_bod"/>
    <DEFINE VAR_NAME="RIB_LOW_POS" VALUE="0 0 -#RIB_ACC_DZ" DESCRIPTION="on Ribs_L_bod"/>
    <DEFINE VAR_NAME="T1_POS" VALUE="-0.030 0 (#TSPINE_L - 0.040)" DESCRIPTION="on Thorax_bod, below the neck bracket"/>
    <DEFINE VAR_NAME="T12_POS" VALUE="-0.030 0 0.050" DESCRIPTION="on Thorax_bod, above the thorax-lumbar adaptor"/>
    <DEFINE VAR_NAME="PELVIS_ACC_POS" VALUE="#LUMB_X 0 (#LUMB_Z - 0.025)" DESCRIPTION="on Pelvis_bod, the lumbar adaptor mount (thesis 2.2.1)"/>
    <DEFINE VAR_NAME="HEAD_ACC_POS" VALUE="#HEAD_CG" DESCRIPTION="on Head_bod, the centre of gravity"/>
  </GROUP_DEFINE>

  <!-- ================================================================================
       Positioning (docs/dotsid.md section 4). Defaults: the seated reference position at
       rest. A deck positions the dummy by defining these names BEFORE it includes this
       file (REDEFINE="IGNORE" keeps the deck's value). Angles rad, lengths m, m/s, rad/s.
       Joint restraints are measured from the reference position: a non-zero joint angle
       here preloads that joint.
       ================================================================================ -->
  <GROUP_DEFINE NAME="Positioning">
    <DEFINE VAR_NAME="POS_PELVIS_X" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="H-point moved along x"/>
    <DEFINE VAR_NAME="POS_PELVIS_Y" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_PELVIS_Z" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_PELVIS_R1" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="whole dummy rotated about x, y, z (successive) at the H-point"/>
    <DEFINE VAR_NAME="POS_PELVIS_R2" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_PELVIS_R3" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V1" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="initial velocity of the dummy (H-point), m/s"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V2" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V3" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V4" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="initial angular velocity of the dummy, rad/s"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V5" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="VEL_PELVIS_V6" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_LUMBAR_LAT" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="lumbar lateral bend (+: to the right)"/>
    <DEFINE VAR_NAME="POS_LUMBAR_FLEX" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="lumbar flexion (+: forward)"/>
    <DEFINE VAR_NAME="POS_NECK_LOW_FLEX" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="lower neck flexion (+: forward)"/>
    <DEFINE VAR_NAME="POS_NECK_UP_FLEX" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="head nod at the occipital pin (+: forward)"/>
    <DEFINE VAR_NAME="POS_HIP_FLEX_L" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="hip (+: knee down)"/>
    <DEFINE VAR_NAME="POS_HIP_FLEX_R" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_KNEE_FLEX_L" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="knee from 90 degrees (+: foot back)"/>
    <DEFINE VAR_NAME="POS_KNEE_FLEX_R" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_ANKLE_L" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="ankle (+: toes down)"/>
    <DEFINE VAR_NAME="POS_ANKLE_R" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="POS_DAMPER" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="rib damper stroke (-: ribs pushed in)"/>
  </GROUP_DEFINE>
</MADYMO_INCLUDE>
