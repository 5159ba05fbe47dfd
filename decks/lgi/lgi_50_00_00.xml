<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 13 of the thesis (table 4.1): the hybrid DoTSID seated on a low-friction
  bench, struck on its left side by the staggered linear guided impactor 50/00/00 (the thorax
  plate 50 mm ahead of the abdomen and pelvis plates), 35.95 kg at 6.3 m/s.
  Simplifications, each with its reason: docs/dotsid.md section 10.
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, LGI 50/00/00 at 6.3 m/s (thesis test 13)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.06" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="LGI_OFFSET_T" VALUE="0.050"/>
  <DEFINE VAR_NAME="LGI_SPEED" VALUE="6.3"/>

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

  <INCLUDE FILE="../dotsid/dotsid_mb_sensors.xml"/>
</MADYMO>
