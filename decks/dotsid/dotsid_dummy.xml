<?xml version="1.0" encoding="UTF-8"?>
<!--
  The hybrid multibody / finite-element DoTSID (thesis chapter 3): the multibody skeleton of
  dotsid_skeleton.xml and dotsid_rib_cage.xml with FE parts supported on its bodies. The foam
  curves (dotsid_foams.xml) and the rib pads (dotsid_rib_pads.xml) are files of their own: the
  thorax component test (decks/components/thorax_component.xml) takes them without the rest. Include it at the root of a load
  case deck, then dotsid_mb_sensors.xml (the same sensors and criteria as the multibody dummy).
  System /DoTSID; frames and positioning as the multibody dummy's (docs/dotsid.md sections 1
  to 4); the FE parts, their materials and what is still left out: docs/dotsid.md section 9.

  FE parts now (dotsid-data.md section 3): the pelvis flesh and outside skin (a bowl around
  the pelvis bone, which is the pelvis body: its faces are supported), the left rib pads on the
  left rib cage body, the left arm foam held at the top of its inner face by the jacket's arm
  pocket (supported on the thoracic spine). The meshes are generated (decks/tools/dotsid_mesh.cpp)
  in their bodies' frames and placed where the bodies start (CRDSYS_OBJECT_1.MB of FE_MODEL).
  The multibody restraints still stand in for the rib bands, hinge and bumpstop.
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <INCLUDE FILE="dotsid_defines.xml"/>

  <INCLUDE FILE="dotsid_foams.xml"/>

  <SYSTEM.MODEL ID="1" NAME="DoTSID" DESCRIPTION="hybrid DoTSID, 50th percentile male, seated reference position">
    <INCLUDE FILE="dotsid_skeleton.xml"/>
    <INCLUDE FILE="dotsid_rib_cage.xml"/>

    <!-- ========================= lower torso: pelvis flesh and skin ========================= -->
    <FE_MODEL ID="1" NAME="Pelvis_fem">
      <CRDSYS_OBJECT_1.MB BODY="Pelvis_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/pelvis.xml"/>
      <!-- PelvisFlesh: FOAM, Cowper-Symonds D = 0.1, p = 2.3 (table F1) -->
      <MATERIAL.FOAM ID="1" NAME="PelvisFlesh_mat" DENSITY="360" LOAD_FUNC="PelvisFlesh_fun" HYS_MODEL="2"
                     RATE_MODEL="COWPER_SYMONDS" RATE_D="0.1" RATE_P="2.3" RATE_FILTER="#FOAM_RATE_FILTER"/>
      <!-- PelvisOutsideSkin: ISOLIN (table F1); 2 mm vinyl -->
      <MATERIAL.ISOLIN ID="2" NAME="PelvisOutsideSkin_mat" DENSITY="1150" E="8.0e6" NU="0.45"/>
      <PROPERTY.SOLID8 ID="1" NAME="PelvisFlesh_prp"/>
      <PROPERTY.SHELL4 ID="2" NAME="PelvisSkin_prp" THICK="0.002"/>
      <PART ID="1" NAME="PelvisFlesh_prt" MATERIAL="PelvisFlesh_mat" PROPERTY="PelvisFlesh_prp"/>
      <PART ID="2" NAME="PelvisOutsideSkin_prt" MATERIAL="PelvisOutsideSkin_mat" PROPERTY="PelvisSkin_prp"/>
      <GROUP_FE NAME="PelvisSkin_grp" PART_LIST="PelvisOutsideSkin_prt"/>
      <SUPPORT NAME="PelvisBone_sup" BODY="Pelvis_bod" GROUP_LIST="PelvisBone_nod"/>
    </FE_MODEL>
    <INITIAL.FE_MODEL FE_MODEL="Pelvis_fem" SETTLE_TIME="#PELVIS_SETTLE_TIME"/>

    <!-- ============================ upper torso: left rib pads ============================ -->
    <INCLUDE FILE="dotsid_rib_pads.xml"/>

    <!-- ============================ upper torso: left arm foam ============================ -->
    <FE_MODEL ID="3" NAME="ArmFoam_L_fem">
      <CRDSYS_OBJECT_1.MB BODY="Thorax_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/arm_foam_l.xml"/>
      <!-- ArmFoam: FOAM, Johnson-Cook D = 0.1, p = 0.1 (table F1) -->
      <MATERIAL.FOAM ID="1" NAME="ArmFoam_mat" DENSITY="40" LOAD_FUNC="ArmFoam_fun" HYS_MODEL="2"
                     RATE_MODEL="JOHNSON_COOK" RATE_D="0.1" RATE_P="0.1" RATE_FILTER="#FOAM_RATE_FILTER"/>
      <PROPERTY.SOLID8 ID="1" NAME="ArmFoam_prp"/>
      <PART ID="1" NAME="ArmFoam_prt" MATERIAL="ArmFoam_mat" PROPERTY="ArmFoam_prp"/>
      <GROUP_FE NAME="ArmFoam_grp" PART_LIST="ArmFoam_prt"/>
      <SUPPORT NAME="ArmFoam_strap_sup" BODY="Thorax_bod" GROUP_LIST="ArmFoam_strap_nod"/>
    </FE_MODEL>
  </SYSTEM.MODEL>

  <!-- The arm foam pressed onto the rib pads (both soft: the element penalty, no characteristic) -->
  <CONTACT.FE_FE NAME="ArmFoam_RibPads_cnt" MASTER_SURFACE="/DoTSID/RibPads_fem/RibPads_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="#FOAM_FRIC"/>
</MADYMO_INCLUDE>
