<?xml version="1.0" encoding="UTF-8"?>
<!--
  The multibody US-DoT side impact dummy (DoTSID), 50th percentile male: 18 rigid bodies,
  the tree of dotsid-data.md section 2 (thesis appendix F, table F1), the segment mass
  properties of section 1 (thesis tables 2.3 to 2.16), joint restraints, the lumbar spine
  cable, the rib damper and the anti-sag spring. No contact surfaces and no FE parts yet.

  Include it at the root of a deck (decks/dotsid/dotsid_mb.xml, dotsid_mb_drop.xml); the
  deck adds control, gravity and sensors (dotsid_mb_sensors.xml). System: /DoTSID.

  Frames (every body): x forward, y left, z up, with the dummy seated facing +x.
  Reference space: origin on the seat surface below the H-point (mid-point of the two hip
  joint centres), z up. The struck side is the left (+y): ribs, damper, TTI sensors.

  Every number, its source or the reason it was chosen: docs/dotsid.md. Names:
  *_bod bodies, *_jnt joints, *_fun functions, *_chr characteristics, *_res restraints,
  *_kel Kelvin elements, *_ori orientations.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <INCLUDE FILE="dotsid_defines.xml"/>

  <!-- contact characteristics of the surfaces (dotsid_mb_surfaces.xml; docs/dotsid.md 11):
       force against penetration, loading and a steeper unloading (HYS_MODEL 2) -->
  <FUNCTION.XY NAME="Arm_cnt_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0      0
      0.040  400
      0.070  1500
      0.090  4000
      0.100  20000
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Arm_cnt_chr" CONTACT_MODEL="FORCE" LOAD_FUNC="Arm_cnt_fun" HYS_MODEL="2" HYS_SLOPE="2e6" DAMP_COEF="200"
                          DESCRIPTION="the 80 mm arm foam and the 25 mm rib pads crushed by a 150 mm plate (the hybrid dummy: 3.6 kN)"/>
  <FUNCTION.XY NAME="Pelvis_cnt_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      0      0
      0.005  300
      0.010  2000
      0.025  8000
      0.040  30000
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Pelvis_cnt_chr" CONTACT_MODEL="FORCE" LOAD_FUNC="Pelvis_cnt_fun" HYS_MODEL="2" HYS_SLOPE="2e6" DAMP_COEF="500"
                          DESCRIPTION="the 50 mm pelvis flesh at the side, rate-stiffened (the hybrid dummy: 7.7 kN); on the bench the dummy's weight sinks it 2 mm"/>

  <SYSTEM.MODEL ID="1" NAME="DoTSID" DESCRIPTION="multibody DoTSID, 50th percentile male, seated reference position">
    <INCLUDE FILE="dotsid_skeleton.xml"/>
    <INCLUDE FILE="dotsid_rib_cage.xml"/>
    <INCLUDE FILE="dotsid_mb_surfaces.xml"/>
  </SYSTEM.MODEL>
</MADYMO_INCLUDE>
