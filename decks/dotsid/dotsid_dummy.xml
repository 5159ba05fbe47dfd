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
    <!-- the rigid parts' NULL geometry (massless surfaces on their bodies, for contacts): docs/dotsid.md 9.7 -->
    <INCLUDE FILE="dotsid_null_geometry.xml"/>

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

    <!-- ====================== abdominal insert: free, retained by contacts ======================
         A foam block in its PVC skin between the pelvis and the rib cage, round the lumbar column
         (thesis 2.2.2, 3.3.2): supported on no body (no COMPENSATE takes it: its 1.455 kg is the
         table's own row), placed with the pelvis. It is held by what surrounds it: the pelvis'
         top, the lumbar column in its hole and the thorax's bottom, rigid (NULL) geometry in the
         source, here surfaces on those bodies (MB_FE below). docs/dotsid.md 9.6. -->
    <FE_MODEL ID="4" NAME="Abdomen_fem">
      <CRDSYS_OBJECT_1.MB BODY="Pelvis_bod"/>
      <CONTROL_FE_TIME_STEP MAX_STEP="#FE_MAX_STEP"/>
      <INCLUDE FILE="mesh/abdomen.xml"/>
      <!-- AbdomenFoam: FOAM, Johnson-Cook D = 0.1, p = 0.1, rho 205 (table F1) -->
      <MATERIAL.FOAM ID="1" NAME="AbdomenFoam_mat" DENSITY="205" LOAD_FUNC="AbdomenFoam_fun" HYS_MODEL="2"
                     RATE_MODEL="JOHNSON_COOK" RATE_D="0.1" RATE_P="0.1" RATE_FILTER="#FOAM_RATE_FILTER"/>
      <!-- AbdomenSkin: ISOLIN membrane (MEM in the thesis' text), rho 1350, E 5.0e6, nu 0.35 (table F1) -->
      <MATERIAL.ISOLIN ID="2" NAME="AbdomenSkin_mat" DENSITY="1350" E="5.0e6" NU="0.35"/>
      <PROPERTY.SOLID8 ID="1" NAME="AbdomenFoam_prp"/>
      <PROPERTY.MEM4 ID="2" NAME="AbdomenSkin_prp" THICK="#ABD_SKIN_T"/>
      <PART ID="1" NAME="AbdomenFoam_prt" MATERIAL="AbdomenFoam_mat" PROPERTY="AbdomenFoam_prp"/>
      <PART ID="2" NAME="AbdomenSkin_prt" MATERIAL="AbdomenSkin_mat" PROPERTY="AbdomenSkin_prp"/>
      <GROUP_FE NAME="AbdomenSkin_grp" PART_LIST="AbdomenSkin_prt"/>
    </FE_MODEL>
    <INITIAL.FE_MODEL FE_MODEL="Abdomen_fem" SETTLE_TIME="#PELVIS_SETTLE_TIME"/>
    <!-- What retains it: the pelvis casting's top (z = 0.100 above the H-point, over the bone and
         flesh and beyond, normal up), the lumbar column (two cylinders of radius 38 mm, one on each lumbar
         body, their axes the bodies' z), the thoracic spine's bottom (the thorax-lumbar adaptor's
         plane, tilted with the thorax, normal down): the source's NULL geometry of those parts. -->
    <!-- both planes wider than the pelvis and the insert: a plane has no depth, so a node that
         bulged out over its edge and came back below it would be left behind it (the solver lets
         a node that got behind a plane beyond its bounds go until it is in front again) -->
    <SURFACE.PLANE NAME="PelvisTop_srf" BODY="Pelvis_bod" POINT_1="-0.200 -0.250 0.100" POINT_2="0.160 -0.250 0.100"
                   POINT_3="-0.200 0.250 0.100"/>
    <SURFACE.CYLINDER NAME="LumbarLow_srf" RADIUS="#ABD_LUMBAR_R" LENGTH="#LUMB_L/2">
      <CRDSYS_OBJECT_1.MB BODY="Lumbar_low_bod" POS="#LUMB_CGX/2 0 #LUMB_L/4" ORIENT="Axis_z_ori"/>
    </SURFACE.CYLINDER>
    <SURFACE.CYLINDER NAME="LumbarUp_srf" RADIUS="#ABD_LUMBAR_R" LENGTH="#LUMB_L/2">
      <CRDSYS_OBJECT_1.MB BODY="Lumbar_up_bod" POS="-#LUMB_CGX/2 0 #LUMB_L/4" ORIENT="Axis_z_ori"/>
    </SURFACE.CYLINDER>
    <SURFACE.PLANE NAME="ThoraxBottom_srf" BODY="Thorax_bod" POINT_1="-0.200 -0.250 0" POINT_2="-0.200 0.250 0"
                   POINT_3="0.200 -0.250 0"/>
    <GROUP_MB NAME="AbdomenCavity_grp" SURFACE_LIST="PelvisTop_srf LumbarLow_srf LumbarUp_srf ThoraxBottom_srf"/>
  </SYSTEM.MODEL>

  <!-- The arm foam pressed onto the rib pads (both soft: the element penalty, no characteristic) -->
  <CONTACT.FE_FE NAME="ArmFoam_RibPads_cnt" MASTER_SURFACE="/DoTSID/RibPads_fem/RibPads_grp"
                 SLAVE_SURFACE="/DoTSID/ArmFoam_L_fem/ArmFoam_grp" FRIC_COEF="#FOAM_FRIC"/>
  <!-- The abdominal insert's skin in its cavity (the surfaces' penalty from the FE step, no
       characteristic; friction: PVC on the painted castings and the rubber column) -->
  <CONTACT.MB_FE NAME="Abdomen_cavity_cnt" MASTER_SURFACE="/DoTSID/AbdomenCavity_grp"
                 SLAVE_SURFACE="/DoTSID/Abdomen_fem/AbdomenSkin_grp" FRIC_COEF="#FOAM_FRIC"/>
</MADYMO_INCLUDE>
