<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 20 of the thesis (chapter 6, dotsid-data.md section 4): the EBS rigid
  impactor 00/100/00 (the abdomen plate 100 mm ahead of the thorax and pelvis plates), 720 kg
  at 5 m/s, into the left side of the hybrid DoTSID without its jacket, seated on the LGI
  tests' bench and held upright by the head tape.

  Speed: 5 m/s, the text's (6.1.1: "for the 00/100/00 impact configurations an initial velocity
  of 5 m/s was opted, since higher velocities could well damage the crash test dummy"); table
  6.1 prints 8 here and 5 for 00/150/100, against that reason: its speed column is taken as
  swapped. Mass 720 kg as test 17 (the table prints 700).

  Tests 19 (with jacket) and 20 (without) cannot differ here: the jacket is not modelled yet
  (docs/dotsid.md 9.5). This is test 20, without the jacket, and so without the arm foam, which
  sits in the jacket's arm pocket: the thesis' test 20 left out "the jacket and arm foam"
  (6.2.4). The dummy deck has no switch to remove a part, so its arm foam is still there (its
  0.15 kg, its strap on the thoracic spine), but the thorax plate is not paired with it: the
  plate passes through it and strikes the rib pads (EBS_THORAX_Y: their outer face, 0.185).

  What else it simplifies, and why (docs/drafts/ebs.md):
  - The abdomen plate strikes nothing at its own height: the abdominal insert, the target of
    this test ("gain insight into abdominal entry loading", 6), is not modelled yet; the plate
    passes between the pelvis (14 mm under its lower edge) and the arm foam (19 mm over its top)
    into the empty abdomen, 100 mm ahead of the others. What this deck shows until the insert
    exists is the thorax and pelvis plates striking the rib pads and the pelvis together (the
    face 2 mm from the rib pads, 6 mm from the pelvis skin).
  - The rest as test 17: left side only, legs hanging on their hips, frictionless rail.
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, EBS 00/100/00 without jacket, 720 kg at 5 m/s (thesis test 20)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.04" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="EBS_XX" VALUE="0"/>
  <DEFINE VAR_NAME="EBS_YY" VALUE="0.100"/>
  <DEFINE VAR_NAME="EBS_ZZ" VALUE="0"/>
  <DEFINE VAR_NAME="EBS_SPEED" VALUE="5"/>
  <DEFINE VAR_NAME="EBS_MASS" VALUE="720"/>
  <DEFINE VAR_NAME="EBS_THORAX_Y" VALUE="0.185" DESCRIPTION="outer face of the rib pads (the arm foam left out with the jacket), m"/>

  <INCLUDE FILE="ebs_common.xml"/>
  <CONTACT.FE_FE NAME="ThoraxPlate_cnt" MASTER_SURFACE="/EBS/ThoraxPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/RibPads_fem/RibPads_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="ThoraxPlate_load" CONTACT="ThoraxPlate_cnt" FILTER="CFC180"/>
</MADYMO>
