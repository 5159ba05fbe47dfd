<?xml version="1.0" encoding="UTF-8"?>
<!--
  Damper component test at 6.5 m/s (thesis table 4.1 test 05): damper_component.xml.
-->
<MADYMO RELEASE="R2021">
  <RUNID>DoTSID damper unit, 4.7 kg impactor along its axis, 6.5 m/s (thesis test 05)</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.04" TIME_STEP="1e-5" INT_MTH="RUNGE_KUTTA"/>
  <CONTROL_OUTPUT TIME_STEP="1e-5" TIME_STEP_ANI="1e-3"/>
  <DEFINE VAR_NAME="DAMPER_IMPACT_SPEED" VALUE="6.5"/>
  <INCLUDE FILE="damper_component.xml"/>
</MADYMO>
