<?xml version="1.0" encoding="UTF-8"?>
<!--
  The hybrid DoTSID's left rib pads (table F1 RibPads; docs/dotsid.md 9): FOAM on the left side
  ribs, their inner face supported on Ribs_L_bod. Included inside the SYSTEM.MODEL after
  dotsid_rib_cage.xml by the hybrid dummy (dotsid_dummy.xml) and the thorax component test
  (decks/components/thorax_component.xml); the curve RibPad_fun and FOAM_RATE_FILTER are
  dotsid_foams.xml's.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <FE_MODEL ID="2" NAME="RibPads_fem">
    <CRDSYS_OBJECT_1.MB BODY="Ribs_L_bod"/>
    <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
    <INCLUDE FILE="mesh/rib_pads.xml"/>
    <!-- RibPads: FOAM, Johnson-Cook D = 15, p = 2 (table F1) -->
    <MATERIAL.FOAM ID="1" NAME="RibPads_mat" DENSITY="123" LOAD_FUNC="RibPad_fun" HYS_MODEL="2"
                   RATE_MODEL="JOHNSON_COOK" RATE_D="15" RATE_P="2" RATE_FILTER="#FOAM_RATE_FILTER"/>
    <PROPERTY.SOLID8 ID="1" NAME="RibPads_prp" FULL_INT="ON"/>
    <PART ID="1" NAME="RibPads_prt" MATERIAL="RibPads_mat" PROPERTY="RibPads_prp"/>
    <GROUP_FE NAME="RibPads_grp" PART_LIST="RibPads_prt"/>
    <SUPPORT NAME="RibPads_sup" BODY="Ribs_L_bod" GROUP_LIST="RibPads_inner_nod"/>
  </FE_MODEL>
</MADYMO_INCLUDE>
