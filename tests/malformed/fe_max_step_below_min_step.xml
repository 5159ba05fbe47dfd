<?xml version="1.0" encoding="UTF-8"?>
<MADYMO RELEASE="R2021">
  <CONTROL_ANALYSIS.TIME TIME_END="0.01" TIME_STEP="1e-5"/>
  <SYSTEM.MODEL ID="1" NAME="Arm">
    <BODY.RIGID ID="1" NAME="Arm_bod" MASS="1" INERTIA="0.1 0.1 0.1 0 0 0"/>
    <JOINT.FREE ID="1" NAME="Arm_jnt">
      <CRDSYS_OBJECT_2.MB BODY="Arm_bod"/>
    </JOINT.FREE>
    <FE_MODEL ID="1" NAME="Pad_fem">
      <CONTROL_FE_TIME_STEP MIN_STEP="1e-5" MAX_STEP="2e-6"/>
      <TABLE TYPE="COORDINATE.CARTESIAN"><![CDATA[
        | ID X Y Z |
        1 0   0   0
        2 0.1 0   0
        3 0.1 0.1 0
        4 0   0.1 0
        5 0   0   0.1
        6 0.1 0   0.1
        7 0.1 0.1 0.1
        8 0   0.1 0.1
      ]]></TABLE>
      <TABLE TYPE="ELEMENT.HEXA8"><![CDATA[
        | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |
        1 1 1 2 3 4 5 6 7 8
      ]]></TABLE>
      <MATERIAL.ISOLIN ID="1" NAME="Pad_mat" DENSITY="1000" E="1e6" NU="0.3"/>
      <PROPERTY.SOLID8 ID="1" NAME="Pad_prp"/>
      <PART ID="1" NAME="Pad_prt" MATERIAL="Pad_mat" PROPERTY="Pad_prp"/>
      <SUPPORT NAME="Pad_sup" BODY="Arm_bod" NODE_LIST="1 2 3 4"/>
    </FE_MODEL>
  </SYSTEM.MODEL>
</MADYMO>
