<?xml version="1.0" encoding="UTF-8"?>
<MADYMO RELEASE="R2021">
  <CONTROL_ANALYSIS.TIME TIME_END="0.01" TIME_STEP="1e-5"/>
  <FUNCTION.XY NAME="Stiff_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0     0
      0.01  1000
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Plate_chr" LOAD_FUNC="Stiff_fun" CONTACT_MODEL="STRESS"/>
  <SYSTEM.REF_SPACE NAME="Ground">
    <SURFACE.PLANE NAME="Floor" POINT_1="-1 -1 0" POINT_2="1 -1 0" POINT_3="-1 1 0" CHAR="Plate_chr"/>
  </SYSTEM.REF_SPACE>
  <SYSTEM.MODEL NAME="S">
    <BODY.RIGID NAME="Ball" MASS="1" INERTIA="0.001 0.001 0.001 0 0 0"/>
    <JOINT.FREE NAME="Free"><CRDSYS_OBJECT_2.MB BODY="Ball"/></JOINT.FREE>
    <SURFACE.CYLINDER NAME="Shell" RADIUS="0.05" LENGTH="0.1" CHAR="Plate_chr"><CRDSYS_OBJECT_1.MB BODY="Ball"/></SURFACE.CYLINDER>
    <FE_MODEL NAME="Block_fem">
      <TABLE TYPE="COORDINATE.CARTESIAN"><![CDATA[
      | ID X Y Z |
      1 0 0 0.1
      2 0.02 0 0.1
      3 0.02 0.02 0.1
      4 0 0.02 0.1
      5 0 0 0.12
      6 0.02 0 0.12
      7 0.02 0.02 0.12
      8 0 0.02 0.12
      ]]></TABLE>
      <TABLE TYPE="ELEMENT.HEXA8"><![CDATA[
      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |
      1 1 1 2 3 4 5 6 7 8
      ]]></TABLE>
      <MATERIAL.ISOLIN NAME="Rubber" DENSITY="1100" E="5e6" NU="0.45"/>
      <PROPERTY.SOLID8 NAME="Solid_prp"/>
      <PART ID="1" NAME="Block_prt" MATERIAL="Rubber" PROPERTY="Solid_prp"/>
      <GROUP_FE NAME="Block_grp" PART_LIST="Block_prt"/>
    </FE_MODEL>
  </SYSTEM.MODEL>
  <CONTACT.MB_MB NAME="Drop" MASTER_SURFACE="/Ground/Floor" SLAVE_SURFACE="/S/Shell"/>
</MADYMO>
