<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 16 of the thesis (table 4.1, 4.3.1: NISSAN's validation test): a 32767 kg
  sled-mounted deformable barrier at 10.2 m/s, its faces urethane and polypropylene foam blocks
  staggered 00/50/50 (the abdomen and pelvis blocks 50 mm ahead of the thorax block: the stagger
  code of dotsid-data.md section 4), into the left side of the hybrid DoTSID seated on the LGI
  tests' bench, held upright by the head tape (decks/lgi/lgi_bench.xml).

  What it simplifies, and why (docs/dotsid.md section 15):
  - The barrier is built here, not the source's (Rekveldt [78], validated against NISSAN's
    foam-block tests, neither available): sled_barrier.xml says what each choice is. Its faces
    are walls wider than what they strike (300 mm front to back), not the LGI's 150 mm plates.
  - The sled starts at its 10.2 m/s, 2 mm from the arm foam, its blocks' foam moving with it.
  - The thorax block strikes first in spite of the stagger: the arm foam stands 85 mm proud of the
    pelvis skin (0.266 against 0.181), more than the pelvis block's 50 mm lead; the pelvis block
    arrives after 37 mm of travel (3.6 ms).
  - The abdomen block strikes the abdominal insert's side (its skin 50 mm inside the arm foam's
    face: 48 mm of travel, 4.7 ms), between the iliac crest (0.186) and the arm foam (0.299);
    its contacts with the pelvis skin and the arm foam are there for what moves into its path.
  - No jacket: the thorax block strikes the arm foam directly (as the LGI and EBS decks).
  - The rest as the LGI decks: left side only, the legs hanging on their hips (no thigh flesh:
    the pelvis block meets only the pelvis skin), a frictionless rail.
  - 35 ms: the pelvis is at the sled's speed after about 20 ms, the T12 after 28 ms, the ribs
    peak by 30 ms. The deck ran 55 ms before the abdomen block struck the abdominal insert; now a
    skin element of the insert, crushed by the block, inverts at 37.7 ms (docs/dotsid.md 15.5).
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, sled with deformable barrier 00/50/50, 32767 kg at 10.2 m/s (thesis test 16)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.035" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="SLED_XX" VALUE="0"/>
  <DEFINE VAR_NAME="SLED_YY" VALUE="0.050"/>
  <DEFINE VAR_NAME="SLED_ZZ" VALUE="0.050"/>
  <DEFINE VAR_NAME="SLED_SPEED" VALUE="10.2"/>
  <DEFINE VAR_NAME="SLED_MASS" VALUE="32767"/>
  <DEFINE VAR_NAME="BARRIER_FRIC" VALUE="0.3" DESCRIPTION="barrier foam on the arm foam and the pelvis vinyl (foam on foam: FOAM_FRIC)"/>

  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    -9.81
        10   -9.81
    ]]></TABLE>
  </FUNCTION.XY>

  <INCLUDE FILE="../dotsid/dotsid_dummy.xml"/>
  <INCLUDE FILE="sled_barrier.xml"/>
  <INCLUDE FILE="../lgi/lgi_bench.xml"/>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="DoTSID"/>

  <CONTACT.MB_FE NAME="Bench_cnt" MASTER_SURFACE="/Lab/Bench_srf" SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp"
                 FRIC_COEF="0.05"/>
  <!-- the blocks' foam master, the dummy's surfaces slave (the element penalty, no characteristic) -->
  <CONTACT.FE_FE NAME="ThoraxBlock_cnt" MASTER_SURFACE="/Sled/ThoraxBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="#BARRIER_FRIC"/>
  <!-- the rib pads reach beyond the arm foam front and back (x -0.150 to 0.107 against -0.115 to
       0.070): the thorax block meets them once it has crushed the arm foam -->
  <CONTACT.FE_FE NAME="ThoraxBlock_rib_cnt" MASTER_SURFACE="/Sled/ThoraxBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/RibPads_fem/RibPads_grp" FRIC_COEF="#BARRIER_FRIC"/>
  <CONTACT.FE_FE NAME="PelvisBlock_cnt" MASTER_SURFACE="/Sled/PelvisBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="#BARRIER_FRIC"/>
  <!-- the abdomen block: the abdominal insert's skin at its height; it meets the pelvis or the arm
       foam only if either moves into its path -->
  <CONTACT.FE_FE NAME="AbdomenBlock_cnt" MASTER_SURFACE="/Sled/AbdomenBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/Abdomen_fem/AbdomenSkin_grp" FRIC_COEF="#BARRIER_FRIC"/>
  <CONTACT.FE_FE NAME="AbdomenBlock_pelvis_cnt" MASTER_SURFACE="/Sled/AbdomenBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="#BARRIER_FRIC"/>
  <CONTACT.FE_FE NAME="AbdomenBlock_arm_cnt" MASTER_SURFACE="/Sled/AbdomenBlock_fem/Foam_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="#BARRIER_FRIC"/>

  <!-- each block's load: its contacts' force on the dummy (CFC180, the load cells' class) -->
  <OUTPUT_CONTACT NAME="ThoraxBlock_load" CONTACT="ThoraxBlock_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="ThoraxBlock_rib_load" CONTACT="ThoraxBlock_rib_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="PelvisBlock_load" CONTACT="PelvisBlock_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="AbdomenBlock_load" CONTACT="AbdomenBlock_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="AbdomenBlock_pelvis_load" CONTACT="AbdomenBlock_pelvis_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="AbdomenBlock_arm_load" CONTACT="AbdomenBlock_arm_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="Bench_contact" CONTACT="Bench_cnt"/>
  <!-- the dummy's lateral speed at the pelvis and T12 accelerometers (it approaches the sled's) -->
  <OUTPUT_BODY NAME="Pelvis_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="#PELVIS_ACC_POS"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="T12_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod" POS="#T12_POS"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Pelvis_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod"/></OUTPUT_BODY>
  <!-- the struck faces where each block's centre meets them, as points of their bodies (their
       travel until the foam or skin under the block deforms), as in decks/ebs/ebs_common.xml -->
  <OUTPUT_BODY NAME="PelvisSide_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.022 0.181 0.014"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="AbdomenSide_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.020 0.170 0.152"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="ArmFoamFace_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod" POS="0.020 0.266 0.134"/></OUTPUT_BODY>
  <!-- the blocks' energies (internal: their crush) -->
  <OUTPUT_FE NAME="ThoraxBlock_energy" FE_MODEL="/Sled/ThoraxBlock_fem"/>
  <OUTPUT_FE NAME="PelvisBlock_energy" FE_MODEL="/Sled/PelvisBlock_fem"/>

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO>
