<?xml version="1.0" encoding="UTF-8"?>
<!--
  Thorax component test at 8.3 m/s (thesis table 4.1 test 10): thorax_component.xml.
-->
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid DoTSID thorax component, 20.75 kg, 165 mm face, 8.3 m/s (thesis test 10)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.04" TIME_STEP="1e-5" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-4" TIME_STEP_ANI="1e-3"/>
  <DEFINE VAR_NAME="THORAX_IMPACT_SPEED" VALUE="8.3"/>
  <INCLUDE FILE="thorax_component.xml"/>
</MADYMO>
