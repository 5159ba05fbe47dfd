<?xml version="1.0" encoding="UTF-8"?>
<!--
  The hybrid DoTSID's foam parameters and reference curves (docs/dotsid.md 9.2), shared by the
  hybrid dummy (dotsid_dummy.xml) and the thorax component test
  (decks/components/thorax_component.xml). Include it at the root, after dotsid_defines.xml and
  before the system whose FE parts name these curves.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <GROUP_DEFINE NAME="Hybrid parts">
    <DEFINE VAR_NAME="PELVIS_SETTLE_TIME" VALUE="0.05" REDEFINE="IGNORE" DESCRIPTION="pre-stressed start of the pelvis flesh, s: four periods of its sag on the bone and the bench (docs/dotsid.md 9)"/>
    <DEFINE VAR_NAME="FOAM_RATE_FILTER" VALUE="2.5e-4" REDEFINE="IGNORE" DESCRIPTION="time constant of the foams' strain-rate filter, s: a 640 Hz corner, above the criteria's FIR100 / CFC180 bands (docs/dotsid.md 9.2)"/>
    <DEFINE VAR_NAME="FE_MAX_STEP" VALUE="5e-6" REDEFINE="IGNORE" DESCRIPTION="longest FE step of the dummy's FE parts, s: their contacts' penalty is made for it whatever the multibody step, so a load case converges in TIME_STEP; 5 us: stiff enough that the bottomed-out arm foam's contact no longer matters (2.5 us changes TTI(d) by 1 %, docs/dotsid.md 10.3)"/>
    <DEFINE VAR_NAME="ABD_M" VALUE="1.455" DESCRIPTION="abdominal insert, foam and skin, kg (table 2.3's row; thesis 2.2.2)"/>
    <DEFINE VAR_NAME="ABD_FOAM_V" VALUE="(0.182*0.339 - 0.082^2)*0.103"
            DESCRIPTION="the insert's foam volume, m^3: the block less the lumbar column's hole (decks/tools/dotsid_mesh.cpp, abdomen())"/>
    <DEFINE VAR_NAME="ABD_SKIN_A" VALUE="2*(0.182*0.339 - 0.082^2) + 2*(0.182 + 0.339)*0.103 + 4*0.082*0.103"
            DESCRIPTION="the insert's skin area, m^2: top, bottom, sides and the hole's walls"/>
    <DEFINE VAR_NAME="ABD_SKIN_T" VALUE="(#ABD_M - 205*#ABD_FOAM_V)/(1350*#ABD_SKIN_A)"
            DESCRIPTION="the insert's PVC skin thickness, m: solved so that foam (205 kg/m^3) and skin (1350) weigh ABD_M (0.87 mm)"/>
    <DEFINE VAR_NAME="ABD_LUMBAR_R" VALUE="0.038" DESCRIPTION="the lumbar column's radius, m (76 mm rubber column, docs/dotsid.md 5): the insert's hole is 82 mm square about it"/>
    <DEFINE VAR_NAME="FOAM_FRIC" VALUE="0.3" REDEFINE="IGNORE" DESCRIPTION="friction between the arm foam and the rib pads (foam on foam through the jacket's fabric)"/>
  </GROUP_DEFINE>

  <!-- Foam reference curves (thesis figure B.3: linear elastic, plateau, densification):
       nominal stress (Pa) against logarithmic strain, compression negative. Quasi-static:
       the rate models scale them (thesis B.33, B.34). Numbers and reasons: docs/dotsid.md 9.2. -->
  <FUNCTION.XY NAME="ArmFoam_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -3.0  -20.0e6
      -2.3  -2.0e6
      -1.8  -0.20e6
      -1.2  -40e3
      -0.05 -15e3
       0     0
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="RibPad_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -2.5  -10.0e6
      -1.8  -1.0e6
      -1.0  -0.15e6
      -0.05 -50e3
       0     0
    ]]></TABLE>
  </FUNCTION.XY>
  <FUNCTION.XY NAME="PelvisFlesh_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -2.3  -1.0e6
      -1.5  -0.10e6
      -0.8  -15e3
      -0.05 -5e3
       0     0
    ]]></TABLE>
  </FUNCTION.XY>
  <!-- The abdominal insert's foam (docs/dotsid.md 9.6): a 205 kg/m^3 polyurethane sealed in its
       PVC skin, firmer than the pelvis flesh at rest, bottoming out from 75 %. -->
  <FUNCTION.XY NAME="AbdomenFoam_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
      -3.0  -30.0e6
      -2.3  -3.0e6
      -1.4  -0.30e6
      -0.7  -40e3
      -0.05 -10e3
       0     0
    ]]></TABLE>
  </FUNCTION.XY>
</MADYMO_INCLUDE>
