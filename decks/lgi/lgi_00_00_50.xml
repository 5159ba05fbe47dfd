<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 15 of the thesis (table 4.1): the hybrid DoTSID seated on a low-friction
  bench, struck on its left side by the staggered linear guided impactor 00/00/50 (the pelvis plate 50 mm ahead of the thorax and abdomen plates),
  35.95 kg at 6.4 m/s. The impactor, bench, tape and contacts are the 50/00/00 deck's
  (lgi_impactor.xml, lgi_bench.xml), the stagger, speed and mass by DEFINEs.
  What it simplifies, and why (docs/dotsid.md section 14):
  - No jacket (its shelf, bridge and tension-only lining are not built, section 9.5): the
    plates strike the arm foam, the abdominal insert and the pelvis skin directly, and the
    insert is held by its cavity's surfaces alone. The thesis' 00/100/00 model needed the
    jacket's lining to keep the abdomen's load from the pelvis (4.2.2).
  - The abdominal insert's foam curve is chosen (no material or component test, thesis 4.1).
  - Only the left side has FE parts; the legs hang on their 1 g hips; the probe's bearings
    are frictionless; the lumbar spine and the castings retaining the insert are surfaces on
    their bodies (the source's NULL geometry).
  - The pelvis plate does not strike first: the arm foam's outer face stands 85 mm outside the
    pelvis skin, more than the plate's 50 mm lead, so the thorax plate reaches the arm foam
    2 mm away and the pelvis plate the skin after 37 mm of travel; the abdomen plate the
    insert after 98 mm. The test's dummy presumably had its arm and jacket closer in; the
    model's arm foam geometry (section 9.1) sets it.
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, LGI 00/00/50 at 6.4 m/s (thesis test 15)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.06" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="LGI_OFFSET_P" VALUE="0.050"/>
  <DEFINE VAR_NAME="LGI_SPEED" VALUE="6.4"/>
  <DEFINE VAR_NAME="LGI_MASS" VALUE="35.95"/>

  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0    -9.81
        10   -9.81
    ]]></TABLE>
  </FUNCTION.XY>

  <INCLUDE FILE="../dotsid/dotsid_dummy.xml"/>
  <INCLUDE FILE="lgi_impactor.xml"/>
  <INCLUDE FILE="lgi_bench.xml"/>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="DoTSID"/>

  <CONTACT.MB_FE NAME="Bench_cnt" MASTER_SURFACE="/Lab/Bench_srf" SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp"
                 FRIC_COEF="0.05"/>
  <CONTACT.FE_FE NAME="ThoraxPlate_cnt" MASTER_SURFACE="/LGI/ThoraxPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <CONTACT.FE_FE NAME="PelvisPlate_cnt" MASTER_SURFACE="/LGI/PelvisPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/Pelvis_fem/PelvisSkin_grp" FRIC_COEF="0.2"/>
  <!-- the abdomen plate on the abdominal insert's skin: 148 mm away, reached late if at all -->
  <CONTACT.FE_FE NAME="AbdomenPlate_cnt" MASTER_SURFACE="/LGI/AbdomenPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/Abdomen_fem/AbdomenSkin_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="ThoraxPlate_contact" CONTACT="ThoraxPlate_cnt"/>
  <OUTPUT_CONTACT NAME="AbdomenPlate_contact" CONTACT="AbdomenPlate_cnt"/>
  <OUTPUT_CONTACT NAME="PelvisPlate_contact" CONTACT="PelvisPlate_cnt"/>
  <OUTPUT_CONTACT NAME="Bench_contact" CONTACT="Bench_cnt"/>
  <OUTPUT_BODY NAME="Pelvis_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod"/></OUTPUT_BODY>
  <!-- points of the struck faces (their bodies' frames): the pelvis skin's side at the plate's
       centre, the arm foam's outer face (as the EBS decks), the insert's side at the abdomen plate -->
  <OUTPUT_BODY NAME="PelvisSide_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Pelvis_bod" POS="-0.022 0.181 0.014"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="ArmFoamFace_pos" SIGNAL_TYPE="LIN_POS"><CRDSYS_OBJECT_1.MB BODY="/DoTSID/Thorax_bod" POS="0.020 0.266 0.134"/></OUTPUT_BODY>

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO>
