<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MADYMO SYSTEM "mtd_3d.dtd">
<!--
  Full-dummy test 18 of the thesis (chapter 6, dotsid-data.md section 4): test 17
  (ebs_00_150_100.xml: EBS 00/150/100, 720 kg at 8 m/s) with the dummy 3 cm higher, "a
  deliberate perturbation on test 17" (6.1.2).

  What it simplifies, and why (docs/drafts/ebs.md):
  - The dummy 3 cm higher is the impactor 3 cm lower (EBS_DZ = -0.03): only the relative height
    matters to the impact, and so the dummy keeps sitting on the LGI bench at z = 0 with its
    head tape (decks/lgi/lgi_bench.xml, a fixed plane) and its settled flesh unchanged.
  - The abdomen plate (now 0.17 to 0.25 above the seat) covers the pelvis' top 16 mm (its flesh
    ends at 0.186): it "should hit the pelvis directly" (thesis 6.2.2). Here it strikes the
    pelvis skin's top row (the sides' upper edge: the only nodes of the pelvis at its height
    that a face can push sideways), pushes it in through the flesh's top cells and over the
    bone's upper edge (the bone box is open at the top, docs/dotsid.md 9.1): about 3 kN, while
    the pelvis plate, from 6.4 ms, carries the pelvis. The thesis' plate "rotates and slips over
    the left iliac wing" (6.2.2, figure 6.7); this rigid plate on its rail cannot rotate, and
    slips over this pelvis for want of a bone face above the flesh. The thesis found the test
    unfit for calibration.
    It is 50 mm ahead of the pelvis plate, so it is the first plate to strike: the face is placed
    so that it starts EBS_GAP from the pelvis skin (EBS_ABD_Y), and the whole impact starts
    50 mm later than in test 17 (the thorax plate 67 mm from the arm foam, the pelvis plate 52 mm
    from the skin).
  - The rest as test 17: no abdomen, no jacket, left side only, frictionless rail.
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID, EBS 00/150/100 with the dummy 3 cm higher, 720 kg at 8 m/s (thesis test 18)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.04" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>

  <DEFINE VAR_NAME="EBS_XX" VALUE="0"/>
  <DEFINE VAR_NAME="EBS_YY" VALUE="0.150"/>
  <DEFINE VAR_NAME="EBS_ZZ" VALUE="0.100"/>
  <DEFINE VAR_NAME="EBS_SPEED" VALUE="8"/>
  <DEFINE VAR_NAME="EBS_MASS" VALUE="720"/>
  <DEFINE VAR_NAME="EBS_DZ" VALUE="-0.030"/>
  <DEFINE VAR_NAME="EBS_ABD_Y" VALUE="0.181" DESCRIPTION="the abdomen plate now at the pelvis' height: the pelvis skin's outer face"/>

  <INCLUDE FILE="ebs_common.xml"/>
  <CONTACT.FE_FE NAME="ThoraxPlate_cnt" MASTER_SURFACE="/EBS/ThoraxPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="ThoraxPlate_load" CONTACT="ThoraxPlate_cnt" FILTER="CFC180"/>
  <CONTACT.FE_FE NAME="AbdomenPlate_arm_cnt" MASTER_SURFACE="/EBS/AbdomenPlate_fem/Face_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="0.2"/>
  <OUTPUT_CONTACT NAME="AbdomenPlate_arm_load" CONTACT="AbdomenPlate_arm_cnt" FILTER="CFC180"/>
</MADYMO>
