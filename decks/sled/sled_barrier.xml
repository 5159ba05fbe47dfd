<?xml version="1.0" encoding="UTF-8"?>
<!--
  The deformable barrier of the thesis' validation test (test 16, table 4.1; thesis 4.3.1): a
  32767 kg sled-mounted impactor at 10.2 m/s whose faces are urethane and polypropylene foam
  blocks, staggered XX/YY/ZZ (m of the thorax / abdomen / pelvis block's struck face ahead of
  the thorax block's reference plane, the stagger code of dotsid-data.md section 4). It strikes
  the dummy's left side (+y), moving along -y. System /Sled.

  The source's barrier model (Rekveldt, thesis reference [78]) and NISSAN's foam-block data are
  not available: this one is built from what the thesis says (a heavy sled, foam block faces,
  urethane and polypropylene, 00/50/50) and documented choices (docs/dotsid.md section 15):
  - The sled: one rigid body on a translational joint to the reference space along -y, free
    (it slows as it pushes; at 32767 kg by about 0.02 m/s), no rail friction, no gravity (the
    rail carries it: LOAD.SYSTEM_ACC acts on /DoTSID only), starting at SLED_SPEED
    (INITIAL.JOINT_VEL) SLED_GAP from the dummy. Its plates ride on it, and the blocks' free
    foam nodes start with their plates (an FE model's free nodes start with the body that
    carries it: CONTROL_FE_MODEL INITIAL_MOTION). The first version of this deck, before the
    solver did that, reached the speed in a 5 ms run-up: a sled given its speed at t = 0 rammed
    its plates into its own resting foam.
  - Three backing plates: rigid bodies (300 mm x face height x 10 mm aluminium) on bracket
    joints to the sled, so each bracket's constraint load is that block's load cell
    (OUTPUT_JOINT_CONSTRAINT, as the LGI's plates).
  - Three foam blocks, FE parts (HEXA8, one point, FOAM; decks/sled/mesh from
    decks/tools/dotsid_mesh.cpp), their back faces supported on their plates, their struck faces
    free, each 100 mm deep. Faces wider and higher than what each strikes (a wall of foam, as a
    door is): 300 mm front to back (the arm foam spans 185 mm, the pelvis 260 mm), the thorax
    block 350 mm high over the arm foam's 306, the pelvis block 225 mm from 25 mm below the seat
    to 14 mm above the iliac crest. A block face smaller than the part it strikes (the LGI's
    150 mm plates) punches into the softer arm foam, and the contact lets the foam's nodes by
    the block's edges and through it (the first version of this deck: docs/dotsid.md 15.1). Thorax and abdomen blocks urethane, the pelvis block polypropylene (a bead foam:
    the pelvis pusher of side-impact door padding; its plateau three times the urethane's).
  - The foams' curves are taken as the blocks' dynamic response at the test's rate (about
    100 1/s: 10 m/s into 100 mm), with no rate model: NISSAN's block data the source fitted were
    dynamic, and the rate models' noise and step dependence of the dummy's foams
    (docs/dotsid.md 10.3) are not added to the barrier. Hysteresis HYS_MODEL 2 (bead and
    cellular foams give back little of their crush energy).
  - Heights (seat frame): thorax 0.285 to 0.635, abdomen 0.205 to 0.280 (it passes between the
    iliac crest, 0.186, and the arm foam, 0.299, as the EBS's abdomen plate), pelvis -0.025 to
    0.200, 5 mm apart; the bench is a plane for the dummy's pelvis skin only (a real bench is
    narrower than the hips, so the barrier passes beside it).
  - Placement: the sled so that the first block to reach the dummy starts SLED_GAP from what it
    strikes: the arm foam's outer face for the thorax block, the pelvis skin's for the pelvis
    block, the abdominal insert's skin for the abdomen block (SLED_ABD_Y).

  A deck defines these first (REDEFINE="IGNORE" keeps the deck's values):
    SLED_XX / SLED_YY / SLED_ZZ   thorax / abdomen / pelvis block ahead, m
    SLED_SPEED, SLED_MASS         initial speed (m/s), total impactor mass (kg)
    SLED_GAP                      the first block's gap at the start, m
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <GROUP_DEFINE NAME="Sled">
    <DEFINE VAR_NAME="SLED_XX" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="thorax block ahead, m"/>
    <DEFINE VAR_NAME="SLED_YY" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="abdomen block ahead, m"/>
    <DEFINE VAR_NAME="SLED_ZZ" VALUE="0" REDEFINE="IGNORE" DESCRIPTION="pelvis block ahead, m"/>
    <DEFINE VAR_NAME="SLED_SPEED" VALUE="10.2" REDEFINE="IGNORE" DESCRIPTION="initial speed, m/s (thesis 4.3)"/>
    <DEFINE VAR_NAME="SLED_MASS" VALUE="32767" REDEFINE="IGNORE" DESCRIPTION="impactor mass: sled, plates and foam, kg (thesis table 4.1)"/>
    <DEFINE VAR_NAME="SLED_GAP" VALUE="0.002" REDEFINE="IGNORE" DESCRIPTION="first block's struck face to the surface it strikes, m"/>
    <DEFINE VAR_NAME="SLED_THORAX_Y" VALUE="0.266" DESCRIPTION="outer face of the arm foam, m (docs/dotsid.md 9.1)"/>
    <DEFINE VAR_NAME="SLED_ABD_Y" VALUE="0.170" DESCRIPTION="outer face of the abdominal insert's skin, m (mid-surface 0.1695 + half its 0.87 mm; docs/dotsid.md 9.1)"/>
    <DEFINE VAR_NAME="SLED_PELVIS_Y" VALUE="0.181" DESCRIPTION="outer face of the pelvis skin, m (mid-surface 0.180 + half its 2 mm)"/>
    <DEFINE VAR_NAME="SLED_Y" VALUE="max(max(#SLED_THORAX_Y + #SLED_XX, #SLED_ABD_Y + #SLED_YY), #SLED_PELVIS_Y + #SLED_ZZ) + #SLED_GAP"
            DESCRIPTION="the reference plane's y at the start (each block's struck face at SLED_Y minus its offset), m"/>
    <DEFINE VAR_NAME="SLED_X" VALUE="-0.022" DESCRIPTION="blocks' centre line, x in the seat frame, m (as the LGI's)"/>
    <DEFINE VAR_NAME="SLED_Z" VALUE="0.270" DESCRIPTION="the sled frame's height, m"/>
    <DEFINE VAR_NAME="SLED_ZT" VALUE="0.460" DESCRIPTION="thorax block centre height, m (0.285 to 0.635)"/>
    <DEFINE VAR_NAME="SLED_ZA" VALUE="0.2425" DESCRIPTION="abdomen block centre height, m (0.205 to 0.280)"/>
    <DEFINE VAR_NAME="SLED_ZP" VALUE="0.0875" DESCRIPTION="pelvis block centre height, m (-0.025 to 0.200)"/>
    <DEFINE VAR_NAME="SLED_DEPTH" VALUE="0.100" DESCRIPTION="foam block depth, m (the meshes')"/>
    <DEFINE VAR_NAME="URETHANE_RHO" VALUE="60" DESCRIPTION="urethane block density, kg/m^3"/>
    <DEFINE VAR_NAME="EPP_RHO" VALUE="45" DESCRIPTION="polypropylene bead foam (EPP) density, kg/m^3"/>
    <DEFINE VAR_NAME="SLED_M_TP" VALUE="2700*0.30*0.35*0.01" DESCRIPTION="thorax backing plate: 300 x 350 x 10 mm aluminium, kg"/>
    <DEFINE VAR_NAME="SLED_M_AP" VALUE="2700*0.30*0.075*0.01" DESCRIPTION="abdomen backing plate: 300 x 75 x 10 mm aluminium, kg"/>
    <DEFINE VAR_NAME="SLED_M_PP" VALUE="2700*0.30*0.225*0.01" DESCRIPTION="pelvis backing plate: 300 x 225 x 10 mm aluminium, kg"/>
    <DEFINE VAR_NAME="SLED_M_FOAM" VALUE="(0.30*0.35 + 0.30*0.075)*#SLED_DEPTH*#URETHANE_RHO + 0.30*0.225*#SLED_DEPTH*#EPP_RHO"
            DESCRIPTION="the three blocks' foam, kg"/>
    <DEFINE VAR_NAME="SLED_M_BODY" VALUE="#SLED_MASS - #SLED_M_TP - #SLED_M_AP - #SLED_M_PP - #SLED_M_FOAM" DESCRIPTION="the sled body's own mass, kg"/>
  </GROUP_DEFINE>

  <!-- Foam block curves (thesis figure B.3: linear elastic, plateau, densification): nominal
       stress (Pa) against logarithmic strain, compression negative; the dynamic curve at the
       test's rate, no rate model. Numbers and reasons: docs/dotsid.md 15.1. -->
  <!-- urethane, 60 kg/m^3: E 1 MPa to 50 kPa, a plateau rising to 0.13 MPa at 59 %, densifying
       from about 75 % (0.4 MPa at 78 %, 4 MPa at 90 %, 40 MPa at 95 %) -->
  <FUNCTION.XY NAME="Urethane_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -3.0  -40.0e6
      -2.3  -4.0e6
      -1.5  -0.40e6
      -0.9  -0.13e6
      -0.4  -90e3
      -0.05 -50e3
       0     0
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- expanded polypropylene bead foam, 45 kg/m^3: E 4 MPa to 0.2 MPa, 0.29 MPa at 25 %, 0.42 MPa
       at 50 %, 1.0 MPa at 75 % (the rising plateau of a bead foam), densified 4 MPa at 86 %,
       40 MPa at 95 % -->
  <FUNCTION.XY NAME="Epp_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -3.0   -40.0e6
      -2.0   -4.0e6
      -1.386 -1.0e6
      -0.693 -0.42e6
      -0.288 -0.29e6
      -0.05  -0.20e6
       0      0
    ]]></TABLE>
  </FUNCTION.XY>

  <SYSTEM.MODEL ID="5" NAME="Sled" DESCRIPTION="sled-mounted deformable barrier">
    <!-- joint x along -y: the direction of travel -->
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <!-- frame at the thorax block's reference plane (the struck faces at -offset), the sled (a
         2.0 x 1.5 x 1.0 m carriage, x y z, for an inertia the translational joint never uses)
         behind it (+y) -->
    <BODY.RIGID ID="1" NAME="Sled_bod" MASS="#SLED_M_BODY" CENTRE_OF_GRAVITY="0 0.9 0"
                INERTIA="#SLED_M_BODY*(1.5^2+1.0^2)/12 #SLED_M_BODY*(2.0^2+1.0^2)/12 #SLED_M_BODY*(2.0^2+1.5^2)/12 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Sled_jnt">
      <CRDSYS_OBJECT_1.MB POS="#SLED_X #SLED_Y #SLED_Z" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Sled_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="Sled_jnt" V1="#SLED_SPEED"/>

    <!-- the backing plates: frame at the centre of the plate's front face (the block's back),
         the plate 10 mm behind it; each on a bracket (its load cell) at its block's offset -->
    <BODY.RIGID ID="2" NAME="ThoraxPlate_bod" MASS="#SLED_M_TP" CENTRE_OF_GRAVITY="0 0.005 0"
                INERTIA="#SLED_M_TP*(0.35^2+0.01^2)/12 #SLED_M_TP*(0.30^2+0.35^2)/12 #SLED_M_TP*(0.30^2+0.01^2)/12 0 0 0"/>
    <JOINT.BRAC ID="2" NAME="ThoraxCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Sled_bod" POS="0 -#SLED_XX+#SLED_DEPTH #SLED_ZT-#SLED_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="ThoraxPlate_bod"/>
    </JOINT.BRAC>
    <BODY.RIGID ID="3" NAME="AbdomenPlate_bod" MASS="#SLED_M_AP" CENTRE_OF_GRAVITY="0 0.005 0"
                INERTIA="#SLED_M_AP*(0.075^2+0.01^2)/12 #SLED_M_AP*(0.30^2+0.075^2)/12 #SLED_M_AP*(0.30^2+0.01^2)/12 0 0 0"/>
    <JOINT.BRAC ID="3" NAME="AbdomenCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Sled_bod" POS="0 -#SLED_YY+#SLED_DEPTH #SLED_ZA-#SLED_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="AbdomenPlate_bod"/>
    </JOINT.BRAC>
    <BODY.RIGID ID="4" NAME="PelvisPlate_bod" MASS="#SLED_M_PP" CENTRE_OF_GRAVITY="0 0.005 0"
                INERTIA="#SLED_M_PP*(0.225^2+0.01^2)/12 #SLED_M_PP*(0.30^2+0.225^2)/12 #SLED_M_PP*(0.30^2+0.01^2)/12 0 0 0"/>
    <JOINT.BRAC ID="4" NAME="PelvisCell_jnt">
      <CRDSYS_OBJECT_1.MB BODY="Sled_bod" POS="0 -#SLED_ZZ+#SLED_DEPTH #SLED_ZP-#SLED_Z"/>
      <CRDSYS_OBJECT_2.MB BODY="PelvisPlate_bod"/>
    </JOINT.BRAC>

    <!-- the foam blocks, each mesh in its plate's frame, the back face supported on the plate -->
    <FE_MODEL ID="1" NAME="ThoraxBlock_fem">
      <CRDSYS_OBJECT_1.MB BODY="ThoraxPlate_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/foam_block_300x350x100.xml"/>
      <MATERIAL.FOAM ID="1" NAME="Urethane_mat" DENSITY="#URETHANE_RHO" LOAD_FUNC="Urethane_fun" HYS_MODEL="2"/>
      <PROPERTY.SOLID8 ID="1" NAME="Foam_prp"/>
      <PART ID="1" NAME="Foam_prt" MATERIAL="Urethane_mat" PROPERTY="Foam_prp"/>
      <GROUP_FE NAME="Foam_grp" PART_LIST="Foam_prt"/>
      <SUPPORT NAME="Back_sup" BODY="ThoraxPlate_bod" GROUP_LIST="Back_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="2" NAME="AbdomenBlock_fem">
      <CRDSYS_OBJECT_1.MB BODY="AbdomenPlate_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/foam_block_300x75x100.xml"/>
      <MATERIAL.FOAM ID="1" NAME="Urethane_mat" DENSITY="#URETHANE_RHO" LOAD_FUNC="Urethane_fun" HYS_MODEL="2"/>
      <PROPERTY.SOLID8 ID="1" NAME="Foam_prp"/>
      <PART ID="1" NAME="Foam_prt" MATERIAL="Urethane_mat" PROPERTY="Foam_prp"/>
      <GROUP_FE NAME="Foam_grp" PART_LIST="Foam_prt"/>
      <SUPPORT NAME="Back_sup" BODY="AbdomenPlate_bod" GROUP_LIST="Back_nod"/>
    </FE_MODEL>
    <FE_MODEL ID="3" NAME="PelvisBlock_fem">
      <CRDSYS_OBJECT_1.MB BODY="PelvisPlate_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/foam_block_300x225x100.xml"/>
      <MATERIAL.FOAM ID="1" NAME="Epp_mat" DENSITY="#EPP_RHO" LOAD_FUNC="Epp_fun" HYS_MODEL="2"/>
      <PROPERTY.SOLID8 ID="1" NAME="Foam_prp"/>
      <PART ID="1" NAME="Foam_prt" MATERIAL="Epp_mat" PROPERTY="Foam_prp"/>
      <GROUP_FE NAME="Foam_grp" PART_LIST="Foam_prt"/>
      <SUPPORT NAME="Back_sup" BODY="PelvisPlate_bod" GROUP_LIST="Back_nod"/>
    </FE_MODEL>
  </SYSTEM.MODEL>

  <!-- the sled's speed and acceleration; each block's load cell (the bracket's load on its
       plate, CFC180 as the LGI's) -->
  <OUTPUT_BODY NAME="Sled_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Sled/Sled_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Sled_acc" SIGNAL_TYPE="LIN_ACC" FILTER="CFC180"><CRDSYS_OBJECT_1.MB BODY="/Sled/Sled_bod"/></OUTPUT_BODY>
  <OUTPUT_JOINT_CONSTRAINT NAME="ThoraxCell_load" JOINT="/Sled/ThoraxCell_jnt" SIGNAL_TYPE="FORCE" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="AbdomenCell_load" JOINT="/Sled/AbdomenCell_jnt" SIGNAL_TYPE="FORCE" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="PelvisCell_load" JOINT="/Sled/PelvisCell_jnt" SIGNAL_TYPE="FORCE" SELECT_OBJECT="CHILD" FILTER="CFC180"/>
</MADYMO_INCLUDE>
