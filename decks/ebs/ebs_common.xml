<?xml version="1.0" encoding="UTF-8"?>
<!--
  What the EBS load cases share (ebs_00_150_100.xml, ebs_00_150_100_high.xml,
  ebs_00_100_00.xml): the hybrid DoTSID under gravity on the LGI tests' bench, held by the
  head tape (decks/lgi/lgi_bench.xml), the EBS impactor (ebs_impactor.xml), the pelvis and
  abdomen plates' contacts, the plates' loads and the dummy's sensors and criteria. Each case
  defines the impactor's stagger, speed and mass first, and pairs its thorax plate itself
  (ThoraxPlate_cnt with an OUTPUT_CONTACT ThoraxPlate_load: the arm foam, or the rib pads
  when the case leaves the arm foam out; with the arm foam, the abdomen plate's contact with it,
  AbdomenPlate_arm_cnt and AbdomenPlate_arm_load). docs/drafts/ebs.md.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    -9.81
        10   -9.81
    ]]></TABLE>
  </FUNCTION.XY>

  <INCLUDE FILE="../dotsid/dotsid_dummy.xml"/>
  <INCLUDE FILE="ebs_impactor.xml"/>
  <INCLUDE FILE="../lgi/lgi_bench.xml"/>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="DoTSID"/>

  <CONTACT.MB_FE NAME="Bench_cnt" MASTER_SURFACE="/Lab/Bench_srf" SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp"
                 FRIC_COEF="0.05"/>
  <!-- the plates' faces master, friction 0.2 (aluminium on vinyl and foam, as the LGI's) -->
  <CONTACT.FE_FE NAME="PelvisPlate_cnt" MASTER_SURFACE="/EBS/PelvisPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="0.2"/>
  <!-- the abdomen plate: nothing at its height (no abdominal insert yet); it meets the pelvis
       if it comes into its path (the dummy 3 cm higher: the skin's top row, the sides' upper
       edge; shells are two-sided, so the plate pushes them in edge-on, where a solid face's
       nodes facing up would not be pushed sideways: docs/drafts/ebs.md), and the arm foam in
       the cases that keep it (AbdomenPlate_arm_cnt there) -->
  <CONTACT.FE_FE NAME="AbdomenPlate_pelvis_cnt" MASTER_SURFACE="/EBS/AbdomenPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="0.2"/>

  <!-- each plate's load: its contacts' force on the dummy (CFC180, the LGI load cells' class) -->
  <OUTPUT_CONTACT NAME="PelvisPlate_load" CONTACT="PelvisPlate_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="AbdomenPlate_pelvis_load" CONTACT="AbdomenPlate_pelvis_cnt" FILTER="CFC180"/>
  <OUTPUT_CONTACT NAME="Bench_contact" CONTACT="Bench_cnt"/>
  <OUTPUT_BODY NAME="Pelvis_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Thorax_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod"/></OUTPUT_BODY>
  <!-- the struck faces where each plate's centre meets them, as points of their bodies (their
       travel, rolling included, until the foam or skin under the plate deforms): the pelvis
       skin facing the pelvis plate and, at its top edge, the abdomen plate (the dummy 3 cm
       higher); the arm foam and the rib pads facing the thorax plate -->
  <OUTPUT_BODY NAME="PelvisSide_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.022 0.181 0.014+#EBS_DZ"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="PelvisCrest_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.022 0.181 0.100"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="ArmFoamFace_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod" POS="0.020 0.266 0.134"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="RibPadFace_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Ribs_L_bod" POS="0.020 0.035 0.004"/></OUTPUT_BODY>

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO_INCLUDE>
