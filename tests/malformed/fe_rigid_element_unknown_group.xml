<?xml version="1.0" encoding="UTF-8"?>
<MADYMO RELEASE="R2021">
  <CONTROL_ANALYSIS.TIME TIME_END="0.01" TIME_STEP="1e-5"/>
  <SYSTEM.MODEL ID="1" NAME="Arm">
    <FE_MODEL ID="1" NAME="Rod_fem">
      <TABLE TYPE="COORDINATE.CARTESIAN"><![CDATA[
        | ID X Y Z |
        1 0   0 0
        2 0.1 0 0
        3 0.2 0 0
      ]]></TABLE>
      <TABLE TYPE="ELEMENT.TRUSS2"><![CDATA[
        | ID PART N1 N2 |
        1 1 1 2
        2 1 2 3
      ]]></TABLE>
      <MATERIAL.ISOLIN ID="1" NAME="Rod_mat" DENSITY="7800" E="2e11" NU="0.3"/>
      <PROPERTY.TRUSS ID="1" NAME="Rod_prp" AREA="1e-4"/>
      <PART ID="1" NAME="Rod_prt" MATERIAL="Rod_mat" PROPERTY="Rod_prp"/>
      <GROUP_FE NAME="Rod_grp" NODE_LIST="1:3"/>
      <RIGID_ELEMENT NAME="Rod_rig" GROUP_LIST="Rod_gpr"/>
    </FE_MODEL>
  </SYSTEM.MODEL>
</MADYMO>
