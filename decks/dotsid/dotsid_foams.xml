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
</MADYMO_INCLUDE>
