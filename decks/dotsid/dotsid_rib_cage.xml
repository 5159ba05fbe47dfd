<?xml version="1.0" encoding="UTF-8"?>
<!--
  The DoTSID's rib cage assembly (thesis 3.3.4: two rigid bodies): the left side ribs on the
  damper rod end's clevis pin and the sternum ballast on the thoracic spine, their restraints
  and the anti-sag spring (bodies and joints 17 and 18 of dotsid-data.md section 2). Included
  inside the SYSTEM.MODEL right after dotsid_skeleton.xml by the multibody dummy
  (dotsid_mb_dummy.xml), the hybrid dummy (dotsid_dummy.xml) and the thorax component test
  (decks/components/thorax_component.xml); the damper component test
  (decks/components/damper_component.xml) leaves it out: there the damper unit is struck on
  its own. Numbers and reasons: docs/dotsid.md sections 1, 2.2 and 5.
-->
<MADYMO_INCLUDE RELEASE="R2021">

  <!-- ================================= bodies ================================= -->
  <!-- 17 left side ribs (the rib cage less the sternum ballast): origin on the clevis pin -->
  <BODY.RIGID ID="17" NAME="Ribs_L_bod" COMPENSATE="ON" MASS="#RB_M"
              CENTRE_OF_GRAVITY="(#RB_X - #DMP_X) (-#DMP_Y0 - #DMP_L) 0"
              INERTIA="#RB_IXX #RB_IYY #RB_IZZ 0 0 0"/>
  <!-- 18 sternum ballast: origin on its centre of gravity -->
  <BODY.RIGID ID="18" NAME="Sternum_bod" MASS="#ST_M" CENTRE_OF_GRAVITY="0 0 0" INERTIA="#ST_IXX #ST_IYY #ST_IZZ 0 0 0"/>

  <!-- ================================= joints ================================= -->
  <!-- 17 left side ribs on the clevis pin, about the vertical axis -->
  <JOINT.REVO ID="17" NAME="Ribs_L_jnt">
    <CRDSYS_OBJECT_1.MB BODY="DamperRod_bod" ORIENT="Axis_z_ori"/>
    <CRDSYS_OBJECT_2.MB BODY="Ribs_L_bod" ORIENT="Axis_z_ori"/>
  </JOINT.REVO>
  <!-- 18 sternum ballast, FREE to the thoracic spine, resisted by Sternum_res -->
  <JOINT.FREE ID="18" NAME="Sternum_jnt">
    <CRDSYS_OBJECT_1.MB BODY="Thorax_bod" POS="#ST_X 0 #Z_C"/>
    <CRDSYS_OBJECT_2.MB BODY="Sternum_bod"/>
  </JOINT.FREE>

  <!-- ==================== load functions (load against deflection) ==================== -->
  <!-- what the (FE) rib bands do in the hybrid model -->
  <FUNCTION.XY NAME="Ribs_rot_fun" DESCRIPTION="ribs on the clevis pin: 500 N m/rad, 1500 beyond 0.2 rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.4  -400
       -0.2  -100
        0       0
        0.2   100
        0.4   400
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Sternum_tra_fun" DESCRIPTION="sternum translations: 2e4 N/m, 1e5 beyond 30 mm">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.05  -2600
       -0.03   -600
        0         0
        0.03    600
        0.05   2600
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Sternum_rot_fun" DESCRIPTION="sternum rotations: 50 N m/rad">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -1  -50
        0    0
        1   50
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="AntiSag_fun" DESCRIPTION="anti-sag coil spring: 3000 N/m">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
       -0.02  -60
        0       0
        0.02   60
    ]]></TABLE>
  </FUNCTION.XY>

  <!-- ============================ characteristics ============================ -->
  <CHARACTERISTIC.LOAD NAME="Ribs_rot_chr" LOAD_FUNC="Ribs_rot_fun" DAMP_COEF="2"/>
  <CHARACTERISTIC.LOAD NAME="Sternum_tra_chr" LOAD_FUNC="Sternum_tra_fun" DAMP_COEF="20"/>
  <CHARACTERISTIC.LOAD NAME="Sternum_rot_chr" LOAD_FUNC="Sternum_rot_fun" DAMP_COEF="0.2"/>
  <CHARACTERISTIC.LOAD NAME="AntiSag_chr" LOAD_FUNC="AntiSag_fun" DAMP_COEF="5"/>

  <!-- ============================== restraints ============================== -->
  <!-- ribs on the clevis pin, sternum ballast -->
  <RESTRAINT.JOINT NAME="Ribs_L_res" JOINT="Ribs_L_jnt" Q1_CHAR="Ribs_rot_chr"/>
  <RESTRAINT.JOINT NAME="Sternum_res" JOINT="Sternum_jnt" Q1_CHAR="Sternum_tra_chr" Q2_CHAR="Sternum_tra_chr" Q3_CHAR="Sternum_tra_chr"
                   Q4_CHAR="Sternum_rot_chr" Q5_CHAR="Sternum_rot_chr" Q6_CHAR="Sternum_rot_chr"/>
  <!-- anti-sag spring, shoulder plate to sternum -->
  <RESTRAINT.KELVIN NAME="AntiSag_kel" CHAR="AntiSag_chr" LENGTH_0="#ANTISAG_L0">
    <POINT_OBJECT_1.MB BODY="Thorax_bod" POS="#AS_X 0 (#TSPINE_L - #AS_DZ)"/>
    <POINT_OBJECT_2.MB BODY="Sternum_bod" POS="0 0 #AS_ST_Z"/>
  </RESTRAINT.KELVIN>

</MADYMO_INCLUDE>
