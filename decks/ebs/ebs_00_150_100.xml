<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 17 of the thesis (chapter 6, dotsid-data.md section 4): the EBS rigid
  impactor 00/150/100 (abdomen plate 150 mm, pelvis plate 100 mm ahead of the thorax plate),
  720 kg at 8 m/s, into the left side of the hybrid DoTSID seated on the LGI tests' bench,
  held upright by the head tape. The surrogate of the FMVSS 214 door loading (thesis 6.1.1).

  Speed: 8 m/s, the text's (6.1.1: the 720 kg 00/150/100 impactor "and an initial velocity of
  8 m/s should provide a similar response as seen in the FMVSS201 experiment"; "for the
  00/100/00 impact configurations an initial velocity of 5 m/s was opted, since higher
  velocities could well damage the crash test dummy"). Table 6.1 prints 5 m/s here and 8 for
  00/100/00: its speed column contradicts the reason the text gives, so it is taken as swapped.
  Mass: 720 kg, the text's and figure 6.1's (the table prints 700).

  What it simplifies, and why (docs/drafts/ebs.md):
  - The abdomen plate strikes nothing at its own height: the dummy has no abdominal insert, no
    jacket and no lumbar-spine geometry yet (docs/dotsid.md 9.5). Its contacts with the pelvis
    skin and the arm foam are there for what moves into its path (the plate passes 14 mm above
    the iliac crest and 19 mm under the arm foam; it touches neither); the thesis' plate
    penetrates the abdomen and "scrapes the lower rib" (6.2.1), which this dummy cannot show.
  - No jacket: the thorax plate strikes the arm foam directly (as in lgi_50_00_00.xml).
  - The rest as the LGI decks: left side only, legs hanging on their hips, frictionless rail.
  - The impactor is one rigid body (ebs_impactor.xml): the plates' loads are their contacts'.
  - 40 ms: the criteria peak by 13 ms, the thorax plate leaves the dummy at 23 ms and the pelvis
    plate at about 39 ms (docs/drafts/ebs.md).
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, EBS 00/150/100, 720 kg at 8 m/s (thesis test 17)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.04" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="EBS_XX" VALUE="0"/>
  <DEFINE VAR_NAME="EBS_YY" VALUE="0.150"/>
  <DEFINE VAR_NAME="EBS_ZZ" VALUE="0.100"/>
  <DEFINE VAR_NAME="EBS_SPEED" VALUE="8"/>
  <DEFINE VAR_NAME="EBS_MASS" VALUE="720"/>

  <INCLUDE FILE="ebs_common.xml"/>
  <CONTACT.FE_FE NAME="ThoraxPlate_cnt" MASTER_SURFACE="/EBS/ThoraxPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="ThoraxPlate_load" CONTACT="ThoraxPlate_cnt" FILTER="CFC180"/>
  <CONTACT.FE_FE NAME="AbdomenPlate_arm_cnt" MASTER_SURFACE="/EBS/AbdomenPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="AbdomenPlate_arm_load" CONTACT="AbdomenPlate_arm_cnt" FILTER="CFC180"/>
</MADYMO>
