<?xml version="1.0" encoding="UTF-8"?>
<!--
  The EBS rigid impactor of the thesis' additional tests (chapter 6, tests 17 to 20 of
  dotsid-data.md section 4): TNO's "Elastische Bots Simulator", a sled of about 720 kg (6.1.1:
  "can propel masses up to 720 kg to a velocity of 8 m/s") carrying three aluminium plates at
  thorax, abdomen and pelvis height, staggered XX/YY/ZZ (mm of the thorax / abdomen / pelvis
  plate ahead of the face). It strikes the dummy's left side (+y), moving along -y. System /EBS.

  What it simplifies, and why:
  - ONE rigid body: sled, face and plates. The EBS plates carry accelerometers, not load cells
    (thesis table 6.2: "uni-ax accelerometer" on each plate), so nothing splits the mass in
    front of a cell from the mass behind it, as the LGI's four bodies do (lgi_impactor.xml);
    "the impactor material is to be aluminium, since this can be considered rigid" (6.1.1).
    A plate's load is its contact's force (OUTPUT_CONTACT in the load case deck).
  - On a translational joint to the reference space, free along its travel with the initial
    speed (it slows as it pushes: that is the mass-sensitivity study of figure 6.1), no rail
    friction ("the friction loss to the environment is negligible", 6.1.1), no gravity (the
    rail carries it: LOAD.SYSTEM_ACC acts on /DoTSID only).
  - The plates' faces are the LGI's NULL-material membranes (decks/lgi/mesh, 150 x 150 mm for
    thorax and pelvis, 150 x 80 mm for the abdomen): the thesis gives no size for the EBS
    plates, and the faces only need to cover what each plate strikes.
  - Plate heights (above the seat, in the dummy's seat frame): thorax 0.44 and pelvis 0.10 as
    the LGI's (between the rib accelerometers; the pelvis flesh's middle). The abdomen plate
    0.24 (0.20 to 0.28), 20 mm below the LGI's: the thesis (6.2.2) says that with the dummy
    3 cm higher "the abdomen plate should hit the pelvis directly", so its lower edge is less
    than 3 cm above the iliac crest (the pelvis flesh's top, 0.186): 14 mm above it here, and
    16 mm into the pelvis' height with EBS_DZ = -0.03; its top edge stays 19 mm below the arm
    foam (0.299 at its lowest corner). At its own height the dummy has nothing yet (no
    abdominal insert, no jacket, no lumbar geometry: docs/dotsid.md 9.5): docs/drafts/ebs.md.
  - Placement: the face so that the first plate to reach the dummy starts EBS_GAP (its
    mid-plane; its contact face 0.5 mm nearer) from the surface it strikes: the arm foam's
    outer face for the thorax plate, the pelvis skin's for the pelvis plate, EBS_ABD_Y for the
    abdomen plate (0: nothing modelled at its height, never the first).

  A deck defines these first (REDEFINE="IGNORE" keeps the deck's values):
    EBS_XX / EBS_YY / EBS_ZZ   thorax / abdomen / pelvis plate ahead of the face, m
    EBS_SPEED                  initial speed, m/s
    EBS_MASS                   impactor mass, kg (figure 6.1 varies it)
    EBS_DZ                     the impactor's height against the seat frame, m (-0.03: the
                               dummy 3 cm higher, test 18)
    EBS_THORAX_Y, EBS_ABD_Y    outermost dummy surface at the thorax / abdomen plate's height
    EBS_GAP                    the first plate's gap, m
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <GROUP_DEFINE NAME="EBS">
    <DEFINE VAR_NAME="EBS_XX" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="thorax plate ahead of the face, m"/>
    <DEFINE VAR_NAME="EBS_YY" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="abdomen plate ahead of the face, m"/>
    <DEFINE VAR_NAME="EBS_ZZ" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="pelvis plate ahead of the face, m"/>
    <DEFINE VAR_NAME="EBS_SPEED" VALUE="8" REDEFINE="IGNORE" DESCRIPTION="initial speed, m/s (thesis 6.1.1)"/>
    <DEFINE VAR_NAME="EBS_MASS" VALUE="720" REDEFINE="IGNORE" DESCRIPTION="impactor mass, kg (thesis 6.1.1, figure 6.1)"/>
    <DEFINE VAR_NAME="EBS_GAP" VALUE="0.002" REDEFINE="IGNORE" DESCRIPTION="first plate's mid-plane to the surface it strikes, m"/>
    <DEFINE VAR_NAME="EBS_DZ" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="impactor height shift, m"/>
    <DEFINE VAR_NAME="EBS_THORAX_Y" VALUE="0.266" REDEFINE="IGNORE" DESCRIPTION="outer face of the arm foam, m (docs/dotsid.md 9.1); the rib pads' 0.185 without it"/>
    <DEFINE VAR_NAME="EBS_ABD_Y" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="outer dummy surface at the abdomen plate's height, m: 0, nothing modelled there"/>
    <DEFINE VAR_NAME="EBS_PELVIS_Y" VALUE="0.181" DESCRIPTION="outer face of the pelvis skin, m (its mid-surface 0.180 + half its 2 mm)"/>
    <DEFINE VAR_NAME="EBS_Y" VALUE="max(max(#EBS_THORAX_Y + #EBS_XX, #EBS_ABD_Y + #EBS_YY), #EBS_PELVIS_Y + #EBS_ZZ) + #EBS_GAP"
            DESCRIPTION="the face's y (the plates' mid-planes at EBS_Y minus their offsets), m"/>
    <DEFINE VAR_NAME="EBS_X" VALUE="-0.022" DESCRIPTION="plates' centre line, x in the seat frame, m (as the LGI's)"/>
    <DEFINE VAR_NAME="EBS_Z" VALUE="0.270 + #EBS_DZ" DESCRIPTION="the face's centre height (the impactor's frame), m"/>
    <DEFINE VAR_NAME="EBS_ZT" VALUE="0.440" DESCRIPTION="thorax plate centre height, m (unshifted)"/>
    <DEFINE VAR_NAME="EBS_ZA" VALUE="0.240" DESCRIPTION="abdomen plate centre height, m (unshifted)"/>
    <DEFINE VAR_NAME="EBS_ZP" VALUE="0.100" DESCRIPTION="pelvis plate centre height, m (unshifted)"/>
  </GROUP_DEFINE>

  <SYSTEM.MODEL ID="4" NAME="EBS" DESCRIPTION="EBS rigid impactor">
    <!-- joint x along -y: the direction of travel -->
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <!-- frame at the face's centre; the sled (a 1.0 x 0.6 x 0.8 m block, x y z, for an inertia
         the translational joint never uses) behind it (+y) -->
    <BODY.RIGID ID="1" NAME="Impactor_bod" MASS="#EBS_MASS" CENTRE_OF_GRAVITY="0 0.30 0"
                INERTIA="#EBS_MASS*(0.6^2+0.8^2)/12 #EBS_MASS*(1.0^2+0.8^2)/12 #EBS_MASS*(1.0^2+0.6^2)/12 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Impactor_jnt">
      <CRDSYS_OBJECT_1.MB POS="#EBS_X #EBS_Y #EBS_Z" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Impactor_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="Impactor_jnt" V1="#EBS_SPEED"/>

    <!-- the plates' faces, each mesh in its plate's frame (centre of the face, normal -y),
         placed on the impactor at its offset -->
    <FE_MODEL ID="1" NAME="ThoraxPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="Impactor_bod" POS="0 -#EBS_XX #EBS_ZT-0.270"/>
      <INCLUDE FILE="../lgi/mesh/plate_150x150.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="Impactor_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="2" NAME="AbdomenPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="Impactor_bod" POS="0 -#EBS_YY #EBS_ZA-0.270"/>
      <INCLUDE FILE="../lgi/mesh/plate_150x80.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="Impactor_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="3" NAME="PelvisPlate_fem">
      <CRDSYS_OBJECT_1.MB BODY="Impactor_bod" POS="0 -#EBS_ZZ #EBS_ZP-0.270"/>
      <INCLUDE FILE="../lgi/mesh/plate_150x150.xml"/>
      <MATERIAL.NULL ID="1" NAME="Aluminium_mat"/>
      <PROPERTY.MEM4 ID="1" NAME="Face_prp" THICK="0.001"/>
      <PART ID="1" NAME="Face_prt" MATERIAL="Aluminium_mat" PROPERTY="Face_prp"/>
      <GROUP_FE NAME="Face_grp" PART_LIST="Face_prt"/>
      <SUPPORT NAME="Face_sup" BODY="Impactor_bod" GROUP_LIST="Plate_nod"/>
    </FE_MODEL>
  </SYSTEM.MODEL>

  <!-- the sled's speed and its accelerometer (the plates' accelerometers of table 6.2 read the
       same: one rigid body) -->
  <OUTPUT_BODY NAME="Impactor_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/EBS/Impactor_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Impactor_acc" SIGNAL_TYPE="LIN_ACC" FILTER="CFC180"><CRDSYS_OBJECT_1.MB BODY="/EBS/Impactor_bod"/></OUTPUT_BODY>
</MADYMO_INCLUDE>
