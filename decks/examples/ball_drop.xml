<?xml version="1.0" encoding="UTF-8"?>
<!-- A 1 kg ball (an ellipsoid surface, radius 50 mm) dropped 0.1 m onto a floor plane: a linear
     contact characteristic (100 kN/m) that unloads four times stiffer (HYS_MODEL 2), so each
     bounce keeps about a quarter of the energy. The first deck to read for CONTACT.MB_MB
     (docs/theory-contact.md); tests/solver/test_contact_mb.cpp checks the same drop against
     its closed form. -->
<MADYMO RELEASE="R2021">
  <RUNID>ball drop on a plane</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_END="0.6" TIME_STEP="2e-5" INT_MTH="RUNGE_KUTTA"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="2e-3"/>
  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0 -9.81
      1 -9.81
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="Ball_load_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0     0
      0.01  1000
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Ball_chr" LOAD_FUNC="Ball_load_fun" HYS_MODEL="2" HYS_SLOPE="4e5"/>
  <SYSTEM.REF_SPACE NAME="Ground">
    <SURFACE.PLANE NAME="Floor_srf" POINT_1="-1 -1 0" POINT_2="1 -1 0" POINT_3="-1 1 0"/>
  </SYSTEM.REF_SPACE>
  <SYSTEM.MODEL NAME="Ball">
    <BODY.RIGID NAME="Ball_bod" MASS="1" INERTIA="0.001 0.001 0.001 0 0 0"/>
    <JOINT.FREE NAME="Ball_jnt"><CRDSYS_OBJECT_2.MB BODY="Ball_bod"/></JOINT.FREE>
    <INITIAL.JOINT_POS JOINT="Ball_jnt" D3="0.15"/>
    <SURFACE.ELLIPSOID NAME="Ball_srf" SEMI_AXIS="0.05 0.05 0.05" CHAR="/Ball_chr">
      <CRDSYS_OBJECT_1.MB BODY="Ball_bod"/>
    </SURFACE.ELLIPSOID>
  </SYSTEM.MODEL>
  <LOAD.SYSTEM_ACC AZ_FUNC="Gravity_fun" SYSTEM_LIST="Ball"/>
  <CONTACT.MB_MB NAME="Floor_cnt" MASTER_SURFACE="/Ground/Floor_srf" SLAVE_SURFACE="/Ball/Ball_srf">
    <CONTACT_FORCE.CHAR CONTACT_TYPE="SLAVE"/>
  </CONTACT.MB_MB>
  <OUTPUT_CONTACT NAME="Floor_force" CONTACT="Floor_cnt"/>
  <OUTPUT_BODY NAME="Ball_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/Ball/Ball_bod"/></OUTPUT_BODY>
</MADYMO>
