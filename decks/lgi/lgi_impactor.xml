<?xml version="1.0" encoding="UTF-8"?>
<!--
  The linear guided impactor (LGI) of the thesis (4.2.1, dotsid-data.md section 4): a probe on
  three low-friction bearings (a translational joint to the reference space, free: it slows as
  it pushes) and three aluminium plates at thorax, abdomen and pelvis height, each on its own
  load cell (a bracket joint to the probe: its constraint load is the load cell's force). The
  plates' faces are NULL-material geometry (decks/tools/dotsid_mesh.cpp) supported on them.
  It strikes the dummy's left side (+y), moving along -y. System /LGI.

  A deck defines the stagger and speed first (REDEFINE="IGNORE" keeps the deck's values):
    LGI_OFFSET_T / _A / _P   thorax / abdomen / pelvis plate ahead of the face mount, m
    LGI_SPEED                initial speed, m/s
    LGI_MASS                 effective mass, kg (35.95; 36.42 for 00/100/00)
    LGI_Y                    the face mount's y (lateral) position, m; LGI_GAP: the gap between
                             the first plate to reach the dummy and what it strikes (2 mm)
  Masses: the thesis' 35.95 kg effective mass for 50/00/00 and 00/00/50 (36.42 with the
  longer rod of 00/100/00): each plate with half its load cell, the probe with the face mount,
  the other load cell halves and the rods. Numbers and reasons: docs/dotsid.md section 10.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <GROUP_DEFINE NAME="LGI">
    <DEFINE VAR_NAME="LGI_OFFSET_T" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_OFFSET_A" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_OFFSET_P" VALUE="0" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_SPEED" VALUE="6.3" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_MASS" VALUE="35.95" REDEFINE="IGNORE" DESCRIPTION="effective mass, kg (thesis table 4.1)"/>
    <DEFINE VAR_NAME="LGI_GAP" VALUE="0.002" REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_ARM_Y" VALUE="0.266" DESCRIPTION="outer face of the arm foam in the seat frame, m (section 9)"/>
    <DEFINE VAR_NAME="LGI_ABD_Y" VALUE="0.170" DESCRIPTION="outer face of the abdominal insert's skin, m (section 9.6)"/>
    <DEFINE VAR_NAME="LGI_PELVIS_Y" VALUE="0.181" DESCRIPTION="outer face of the pelvis skin, m (section 9.1)"/>
    <!-- the face mount so that the first plate to reach the dummy starts LGI_GAP from what it
         strikes (each plate's face at LGI_Y less its offset): 50/00/00 the thorax plate, 00/100/00
         the abdomen plate; in 00/00/50 still the thorax plate (the arm foam stands 85 mm outside
         the pelvis skin, more than the pelvis plate's 50 mm lead) -->
    <DEFINE VAR_NAME="LGI_Y" VALUE="#LGI_GAP + max(#LGI_ARM_Y + #LGI_OFFSET_T, max(#LGI_ABD_Y + #LGI_OFFSET_A, #LGI_PELVIS_Y + #LGI_OFFSET_P))"
            REDEFINE="IGNORE"/>
    <DEFINE VAR_NAME="LGI_X" VALUE="-0.022" DESCRIPTION="plates' centre line, x in the seat frame, m: the arm foam's and the pelvis' middle"/>
    <DEFINE VAR_NAME="LGI_Z" VALUE="0.270" DESCRIPTION="face mount centre height above the seat, m"/>
    <DEFINE VAR_NAME="LGI_ZT" VALUE="0.440" DESCRIPTION="thorax plate centre height, m: between the rib accelerometers (0.374, 0.494)"/>
    <DEFINE VAR_NAME="LGI_ZA" VALUE="0.260" DESCRIPTION="abdomen plate centre height, m"/>
    <DEFINE VAR_NAME="LGI_ZP" VALUE="0.100" DESCRIPTION="pelvis plate centre height, m: the pelvis flesh's middle (0 to 0.186)"/>
    <DEFINE VAR_NAME="LGI_M_T" VALUE="1.2" DESCRIPTION="thorax plate: 150 x 150 x 15 mm aluminium (0.91 kg) + half a load cell"/>
    <DEFINE VAR_NAME="LGI_M_A" VALUE="0.8" DESCRIPTION="abdomen plate: 150 x 80 x 15 mm (0.49 kg) + half a load cell"/>
    <DEFINE VAR_NAME="LGI_M_P" VALUE="1.2" DESCRIPTION="pelvis plate, as the thorax plate"/>
    <DEFINE VAR_NAME="LGI_M_PROBE" VALUE="#LGI_MASS - #LGI_M_T - #LGI_M_A - #LGI_M_P"/>
  </GROUP_DEFINE>

  <SYSTEM.MODEL ID="2" NAME="LGI" DESCRIPTION="linear guided impactor">
    <!-- joint x along -y: the direction of travel -->
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <!-- the probe: frame at the face mount's centre, the 770 mm tube behind it (+y) -->
    <BODY.RIGID ID="1" NAME="Probe_bod" MASS="#LGI_M_PROBE" CENTRE_OF_GRAVITY="0 0.30 0"
                INERTIA="#LGI_M_PROBE*0.77^2/12 0.05 #LGI_M_PROBE*0.77^2/12 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Probe_jnt">
      <CRDSYS_OBJECT_1.MB POS="#LGI_X #LGI_Y #LGI_Z" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Probe_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="Probe_jnt" V1="#LGI_SPEED"/>
    <!-- the plates: frame at the face's centre, the plate 15 mm thick behind it -->
    <BODY.RIGID ID="2" NAME="ThoraxPlate_bod" MASS="#LGI_M_T" CENTRE_OF_GRAVITY="0 0.0075 0"
                INERTIA="#LGI_M_T*(0.15^2+0.015^2)/12 #LGI_M_T*(2*0.15^2)/12 #LGI_M_T*(0.15^2+0.015^2)/12 0 0 0"/>
    <JOINT.BRAC ID="2" NAME="ThoraxCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Probe_bod" POS="0 -#LGI_OFFSET_T #LGI_ZT-#LGI_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="ThoraxPlate_bod"/>
    </JOINT.BRAC>
    <BODY.RIGID ID="3" NAME="AbdomenPlate_bod" MASS="#LGI_M_A" CENTRE_OF_GRAVITY="0 0.0075 0"
                INERTIA="#LGI_M_A*(0.08^2+0.015^2)/12 #LGI_M_A*(0.15^2+0.08^2)/12 #LGI_M_A*(0.15^2+0.015^2)/12 0 0 0"/>
    <JOINT.BRAC ID="3" NAME="AbdomenCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Probe_bod" POS="0 -#LGI_OFFSET_A #LGI_ZA-#LGI_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="AbdomenPlate_bod"/>
    </JOINT.BRAC>
    <BODY.RIGID ID="4" NAME="PelvisPlate_bod" MASS="#LGI_M_P" CENTRE_OF_GRAVITY="0 0.0075 0"
                INERTIA="#LGI_M_P*(0.15^2+0.015^2)/12 #LGI_M_P*(2*0.15^2)/12 #LGI_M_P*(0.15^2+0.015^2)/12 0 0 0"/>
    <JOINT.BRAC ID="4" NAME="PelvisCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Probe_bod" POS="0 -#LGI_OFFSET_P #LGI_ZP-#LGI_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="PelvisPlate_bod"/>
    </JOINT.BRAC>

    <!-- the faces as planes too, for the multibody dummy's ellipsoids: normal (P2 - P1) x (P3 - P1) = -y -->
    <SURFACE.PLANE NAME="ThoraxPlate_srf" BODY="ThoraxPlate_bod" POINT_1="-0.075 0 -0.075" POINT_2="0.075 0 -0.075" POINT_3="-0.075 0 0.075"/>
    <SURFACE.PLANE NAME="AbdomenPlate_srf" BODY="AbdomenPlate_bod" POINT_1="-0.075 0 -0.04" POINT_2="0.075 0 -0.04" POINT_3="-0.075 0 0.04"/>
    <SURFACE.PLANE NAME="PelvisPlate_srf" BODY="PelvisPlate_bod" POINT_1="-0.075 0 -0.075" POINT_2="0.075 0 -0.075" POINT_3="-0.075 0 0.075"/>
    <FE_MODEL ID="1" NAME="ThoraxPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="ThoraxPlate_bod"/>
      <INCLUDE FILE="mesh/plate_150x150.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="ThoraxPlate_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="2" NAME="AbdomenPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="AbdomenPlate_bod"/>
      <INCLUDE FILE="mesh/plate_150x80.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="AbdomenPlate_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="3" NAME="PelvisPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="PelvisPlate_bod"/>
      <INCLUDE FILE="mesh/plate_150x150.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="PelvisPlate_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
  </SYSTEM.MODEL>

  <!-- the plates' load cells: the force the probe puts on each plate -->
  <OUTPUT_JOINT_CONSTRAINT NAME="ThoraxPlate_load" JOINT="/LGI/ThoraxCell_jnt" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="AbdomenPlate_load" JOINT="/LGI/AbdomenCell_jnt" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="PelvisPlate_load" JOINT="/LGI/PelvisCell_jnt" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
  <OUTPUT_BODY NAME="Probe_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/LGI/Probe_bod"/></OUTPUT_BODY>
</MADYMO_INCLUDE>
