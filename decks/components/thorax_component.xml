<?xml version="1.0" encoding="UTF-8"?>
<!--
  Thorax component test (thesis 4.2.1, table 4.1 test 10): the thoracic spine mounted on support
  brackets at its neck bracket and lumbar interfaces, the left side of the rib cage struck by a
  linear guided impactor of 20.75 kg with a flat face of 165 mm diameter. Included by
  thorax_41.xml and thorax_83.xml, which define the speed (THORAX_IMPACT_SPEED) first.
  docs/drafts/components.md (to become docs/dotsid.md section 12).

  What it simplifies, and why:
  - The upper torso is the hybrid dummy's: the skeleton (dotsid_skeleton.xml), the rib cage
    (dotsid_rib_cage.xml) and the rib pads (dotsid_rib_pads.xml, with the foam curves of
    dotsid_foams.xml). The arm foam is left out, and so are the pelvis flesh and skin: the
    thesis tested and calibrated the thorax without the jacket and arm foam (it tuned the rib
    padding and hinge on this test, 4.2.1, and later found the too-stiff part of LGI 50/00/00
    "has to be either the arm foam or the jacket" because "the results of the thorax component
    calibration" did not warrant it, 4.2.2; it lists no component test of the arm foam). The
    face strikes the rib pads directly.
  - The brackets: the pelvis and lumbar joints locked at the deck's root (INITIAL.JOINT_STATUS
    LOCK; the lumbar restraint then does nothing, and the check says so), so the thoracic spine
    stays in its reference position. Neck, head and legs ride on the held spine and take no load
    (in the test they are off; here they are dynamically cut off by the held spine).
  - No gravity: the rib cage would start sagging out of its unloaded reference position on its
    restraints (the multibody dummy has no pre-stressed start), a ringing the test, which starts
    at rest, does not have; 1 g against impacts of tens of g.
  - The rib cage's load path is the skeleton's: pads, ribs, clevis, damper (Kelvin element on
    the translational joint), its spherical mount on the spine. The leather hinge, rib bands and
    the bumpstop are not modelled yet: the multibody restraints stand in for them (the damper's
    compression stop for the bumpstop), so the thesis' fourth signal, the bumpstop load, has no
    counterpart; the damper mount's load (Damper_mount_load) is the whole load into the spine.
  - The face is the end face of a SURFACE.CYLINDER (radius 0.0825 m) on the impactor body,
    CONTACT.MB_FE with the rib pads (friction 0.2), aimed at the damper axis (between the rib
    accelerometers), 2 mm from the pads. The impactor runs on a frictionless translational joint
    along -y. The contact has a characteristic of its own, a stiff linear stress: the penalty
    from the pads' elements (the pelvis deck's choice) follows their modulus as they densify
    under the face, and gave back more than it took (the contact energy ended at -30 J of the
    174 J impact at 4.1 m/s, -225 J of 715 J at 8.3 m/s; docs/theory-contact.md section 5
    names the defect).
-->
<MADYMO_INCLUDE RELEASE="R2021">
  <INCLUDE FILE="../dotsid/dotsid_defines.xml"/>
  <DEFINE VAR_NAME="FE_MAX_STEP" VALUE="1e-5" DESCRIPTION="the rib pads' longest FE step, s: their one contact has its own characteristic (Face_chr), so the penalty's 5 us of the dummy (docs/dotsid.md 10.3) would only halve the step for nothing"/>
  <INCLUDE FILE="../dotsid/dotsid_foams.xml"/>

  <GROUP_DEFINE NAME="Thorax test">
    <DEFINE VAR_NAME="THORAX_IMPACTOR_M" VALUE="20.75" DESCRIPTION="impactor effective mass, kg (thesis 4.2.1)"/>
    <DEFINE VAR_NAME="THORAX_FACE_R" VALUE="0.165/2" DESCRIPTION="impactor face radius, m (165 mm face)"/>
    <DEFINE VAR_NAME="THORAX_GAP" VALUE="0.002" DESCRIPTION="face to rib pads at the start, m"/>
    <DEFINE VAR_NAME="RIB_PAD_Y" VALUE="0.035" DESCRIPTION="outer face of the rib pads from the clevis pin, m (docs/dotsid.md 9.1)"/>
    <!-- the face's centre in the seat frame: on the damper axis (dotsid_defines.xml), THORAX_GAP
         out from the pads' outer face (the clevis pin, DMP_Y0 + DMP_L, plus RIB_PAD_Y) -->
    <DEFINE VAR_NAME="THORAX_FACE_Y" VALUE="#DMP_Y0 + #DMP_L + #RIB_PAD_Y + #THORAX_GAP"/>
  </GROUP_DEFINE>

  <SYSTEM.MODEL ID="1" NAME="DoTSID" DESCRIPTION="the DoTSID upper torso on its brackets: skeleton, rib cage and rib pads">
    <INCLUDE FILE="../dotsid/dotsid_skeleton.xml"/>
    <INCLUDE FILE="../dotsid/dotsid_rib_cage.xml"/>
    <INCLUDE FILE="../dotsid/dotsid_rib_pads.xml"/>
  </SYSTEM.MODEL>

  <!-- the brackets at the neck and lumbar mounts: the thoracic spine does not move -->
  <INITIAL.JOINT_STATUS JOINT="/DoTSID/Pelvis_jnt" STATUS="LOCK"/>
  <INITIAL.JOINT_STATUS JOINT="/DoTSID/Lumbar_jnt" STATUS="LOCK"/>

  <SYSTEM.MODEL ID="2" NAME="Impactor" DESCRIPTION="thorax component impactor">
    <!-- joint x along -y: the direction of travel -->
    <ORIENTATION.SUCCESSIVE_ROT NAME="Travel_ori" AXIS_1="Z" R1="-pi/2"/>
    <ORIENTATION.SUCCESSIVE_ROT NAME="Axis_y_ori" AXIS_1="Z" R1="pi/2"/>
    <BODY.RIGID ID="1" NAME="Impactor_bod" MASS="#THORAX_IMPACTOR_M" CENTRE_OF_GRAVITY="0 0.30 0" INERTIA="1.0 0.05 1.0 0 0 0"/>
    <JOINT.TRAN ID="1" NAME="Impactor_jnt">
      <CRDSYS_OBJECT_1.MB POS="#DMP_AXIS_X #THORAX_FACE_Y #DMP_AXIS_Z" ORIENT="Travel_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Impactor_bod" ORIENT="Travel_ori"/>
    </JOINT.TRAN>
    <INITIAL.JOINT_VEL JOINT="Impactor_jnt" V1="#THORAX_IMPACT_SPEED"/>
    <!-- the face: a 165 mm disc, 20 mm thick, its axis along y, its -y face at the body's origin -->
    <SURFACE.CYLINDER NAME="Face_srf" RADIUS="#THORAX_FACE_R" LENGTH="0.020">
      <CRDSYS_OBJECT_1.MB BODY="Impactor_bod" POS="0 0.010 0" ORIENT="Axis_y_ori"/>
    </SURFACE.CYLINDER>
  </SYSTEM.MODEL>

  <!-- the face on the rib pads: a linear contact stress of 2e9 Pa/m (0.8 mm at the 1.6 MPa of the
       8.3 m/s peak over the face, 6 % of the pads' 12.5 mm elements), damped at 0.3 of a face
       node's critical value (2 x 0.3 x sqrt(2e9 Pa/m x 1.15e-4 kg / 1.5e-4 m^2), in Pa s/m); the
       contact springs then keep the FE model at one cycle per multibody step (occusim check) -->
  <FUNCTION.XY NAME="Face_fun">
    <TABLE TYPE="XY_PAIR"><![CDATA[
      | XI YI |
        0      0
        0.001  2.0e6
    ]]></TABLE>
  </FUNCTION.XY>
  <CHARACTERISTIC.CONTACT NAME="Face_chr" CONTACT_MODEL="STRESS" LOAD_FUNC="Face_fun" DAMP_COEF="2.4e4"/>
  <CONTACT.MB_FE NAME="Face_cnt" MASTER_SURFACE="/Impactor/Face_srf" SLAVE_SURFACE="/DoTSID/RibPads_fem/RibPads_grp" FRIC_COEF="0.2">
    <CONTACT_FORCE.CHAR CHAR="Face_chr"/>
  </CONTACT.MB_FE>
  <OUTPUT_CONTACT NAME="Face_force" CONTACT="Face_cnt"/>
  <OUTPUT_BODY NAME="Impactor_acc" SIGNAL_TYPE="LIN_ACC" FILTER="CFC180"><CRDSYS_OBJECT_1.MB BODY="/Impactor/Impactor_bod"/></OUTPUT_BODY>
  <OUTPUT_BODY NAME="Impactor_vel" SIGNAL_TYPE="LIN_VEL"><CRDSYS_OBJECT_1.MB BODY="/Impactor/Impactor_bod"/></OUTPUT_BODY>
  <!-- the test's signals: rib accelerations (body axes, FIR100 as the regulation), the damper
       displacement (D1 < 0: compression); and the load the damper mount puts into the spine -->
  <OUTPUT_BODY NAME="Rib_up_acc" SIGNAL_TYPE="LIN_ACC" CRDSYS="OBJECT_1" FILTER="FIR100">
    <CRDSYS_OBJECT_1.MB BODY="/DoTSID/Ribs_L_bod" POS="#RIB_UP_POS"/>
  </OUTPUT_BODY>
  <OUTPUT_BODY NAME="Rib_low_acc" SIGNAL_TYPE="LIN_ACC" CRDSYS="OBJECT_1" FILTER="FIR100">
    <CRDSYS_OBJECT_1.MB BODY="/DoTSID/Ribs_L_bod" POS="#RIB_LOW_POS"/>
  </OUTPUT_BODY>
  <OUTPUT_JOINT_DOF NAME="Damper_stroke" JOINT="/DoTSID/DamperRod_jnt"/>
  <OUTPUT_RESTRAINT NAME="Damper_force" RESTRAINT="/DoTSID/Damper_kel"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="Damper_mount_load" JOINT="/DoTSID/Damper_jnt" SELECT_OBJECT="PARENT" FILTER="CFC180"/>
  <INJURY.PEAK NAME="Impactor_peak_y" OUTPUT="Impactor_acc" COMPONENT="Y"/>
  <INJURY.PEAK NAME="Rib_up_peak_y" OUTPUT="Rib_up_acc" COMPONENT="Y"/>
  <INJURY.PEAK NAME="Rib_low_peak_y" OUTPUT="Rib_low_acc" COMPONENT="Y"/>
</MADYMO_INCLUDE>
