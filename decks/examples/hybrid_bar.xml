<?xml version="1.0" encoding="UTF-8"?>
<MADYMO RELEASE="R2021">
  <RUNID>Hybrid bar: a rubber bar (one-point hexahedra) carried by a rigid arm that swings on a hinge under gravity</RUNID>
  <CONTROL_ANALYSIS.TIME TIME_START="0" TIME_END="0.3" TIME_STEP="1e-4" INT_MTH="EULER"/>
  <CONTROL_OUTPUT TIME_STEP="1e-3" TIME_STEP_ANI="5e-3"/>
  <FUNCTION.XY NAME="Gravity_fun">
    <TABLE TYPE="XY_PAIR">
    <![CDATA[
      | XI YI |
        0   -9.81
        10  -9.81
    ]]>
    </TABLE>
  </FUNCTION.XY>
  <SYSTEM.MODEL ID="1" NAME="Arm">
    <!-- The arm: 1 kg, 0.2 m long, hinged at its far end; the bar is supported on its near end. -->
    <BODY.RIGID ID="1" NAME="Arm_bod" MASS="1" CENTRE_OF_GRAVITY="-0.1 0 0" INERTIA="1e-4 3.4e-3 3.4e-3 0 0 0"/>
    <JOINT.REVO ID="1" NAME="Hinge_jnt">
      <CRDSYS_OBJECT_1.MB POS="-0.2 0 1" ORIENT="Hinge_ori"/>
      <CRDSYS_OBJECT_2.MB BODY="Arm_bod" POS="-0.2 0 0" ORIENT="Hinge_ori"/>
    </JOINT.REVO>
    <ORIENTATION.SUCCESSIVE_ROT NAME="Hinge_ori" AXIS_1="Z" R1="pi/2"/>
    <INITIAL.JOINT_VEL JOINT="Hinge_jnt" V1="2"/>
    <FE_MODEL ID="1" NAME="Bar_fem">
      <CONTROL_FE_TIME_STEP REDUCTION_FACTOR="0.9"/>
      <TABLE TYPE="COORDINATE.CARTESIAN">
      <![CDATA[
        | ID X Y Z |
        1 0 -0.02 0.98
        2 0.05 -0.02 0.98
        3 0.1 -0.02 0.98
        4 0.15 -0.02 0.98
        5 0.2 -0.02 0.98
        6 0.25 -0.02 0.98
        7 0.3 -0.02 0.98
        8 0.35 -0.02 0.98
        9 0.4 -0.02 0.98
        10 0 0 0.98
        11 0.05 0 0.98
        12 0.1 0 0.98
        13 0.15 0 0.98
        14 0.2 0 0.98
        15 0.25 0 0.98
        16 0.3 0 0.98
        17 0.35 0 0.98
        18 0.4 0 0.98
        19 0 0.02 0.98
        20 0.05 0.02 0.98
        21 0.1 0.02 0.98
        22 0.15 0.02 0.98
        23 0.2 0.02 0.98
        24 0.25 0.02 0.98
        25 0.3 0.02 0.98
        26 0.35 0.02 0.98
        27 0.4 0.02 0.98
        28 0 -0.02 1
        29 0.05 -0.02 1
        30 0.1 -0.02 1
        31 0.15 -0.02 1
        32 0.2 -0.02 1
        33 0.25 -0.02 1
        34 0.3 -0.02 1
        35 0.35 -0.02 1
        36 0.4 -0.02 1
        37 0 0 1
        38 0.05 0 1
        39 0.1 0 1
        40 0.15 0 1
        41 0.2 0 1
        42 0.25 0 1
        43 0.3 0 1
        44 0.35 0 1
        45 0.4 0 1
        46 0 0.02 1
        47 0.05 0.02 1
        48 0.1 0.02 1
        49 0.15 0.02 1
        50 0.2 0.02 1
        51 0.25 0.02 1
        52 0.3 0.02 1
        53 0.35 0.02 1
        54 0.4 0.02 1
        55 0 -0.02 1.02
        56 0.05 -0.02 1.02
        57 0.1 -0.02 1.02
        58 0.15 -0.02 1.02
        59 0.2 -0.02 1.02
        60 0.25 -0.02 1.02
        61 0.3 -0.02 1.02
        62 0.35 -0.02 1.02
        63 0.4 -0.02 1.02
        64 0 0 1.02
        65 0.05 0 1.02
        66 0.1 0 1.02
        67 0.15 0 1.02
        68 0.2 0 1.02
        69 0.25 0 1.02
        70 0.3 0 1.02
        71 0.35 0 1.02
        72 0.4 0 1.02
        73 0 0.02 1.02
        74 0.05 0.02 1.02
        75 0.1 0.02 1.02
        76 0.15 0.02 1.02
        77 0.2 0.02 1.02
        78 0.25 0.02 1.02
        79 0.3 0.02 1.02
        80 0.35 0.02 1.02
        81 0.4 0.02 1.02
      ]]>
      </TABLE>
      <TABLE TYPE="ELEMENT.HEXA8">
      <![CDATA[
        | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |
        1 1 1 2 11 10 28 29 38 37
        2 1 2 3 12 11 29 30 39 38
        3 1 3 4 13 12 30 31 40 39
        4 1 4 5 14 13 31 32 41 40
        5 1 5 6 15 14 32 33 42 41
        6 1 6 7 16 15 33 34 43 42
        7 1 7 8 17 16 34 35 44 43
        8 1 8 9 18 17 35 36 45 44
        9 1 10 11 20 19 37 38 47 46
        10 1 11 12 21 20 38 39 48 47
        11 1 12 13 22 21 39 40 49 48
        12 1 13 14 23 22 40 41 50 49
        13 1 14 15 24 23 41 42 51 50
        14 1 15 16 25 24 42 43 52 51
        15 1 16 17 26 25 43 44 53 52
        16 1 17 18 27 26 44 45 54 53
        17 1 28 29 38 37 55 56 65 64
        18 1 29 30 39 38 56 57 66 65
        19 1 30 31 40 39 57 58 67 66
        20 1 31 32 41 40 58 59 68 67
        21 1 32 33 42 41 59 60 69 68
        22 1 33 34 43 42 60 61 70 69
        23 1 34 35 44 43 61 62 71 70
        24 1 35 36 45 44 62 63 72 71
        25 1 37 38 47 46 64 65 74 73
        26 1 38 39 48 47 65 66 75 74
        27 1 39 40 49 48 66 67 76 75
        28 1 40 41 50 49 67 68 77 76
        29 1 41 42 51 50 68 69 78 77
        30 1 42 43 52 51 69 70 79 78
        31 1 43 44 53 52 70 71 80 79
        32 1 44 45 54 53 71 72 81 80
      ]]>
      </TABLE>
      <MATERIAL.ISOLIN ID="1" NAME="Rubber_mat" DENSITY="1100" E="5e6" NU="0.45"/>
      <PROPERTY.SOLID8 ID="1" NAME="Solid_prp"/>
      <PART ID="1" NAME="Bar_prt" MATERIAL="Rubber_mat" PROPERTY="Solid_prp"/>
      <SUPPORT NAME="Bar_sup" BODY="Arm_bod" NODE_LIST="1 10 19 28 37 46 55 64 73"/>
    </FE_MODEL>
  </SYSTEM.MODEL>
  <LOAD.SYSTEM_ACC NAME="Gravity" AZ_FUNC="Gravity_fun" SYSTEM_LIST="Arm"/>
  <OUTPUT_JOINT_DOF NAME="Hinge_angle" JOINT="/Arm/Hinge_jnt"/>
  <OUTPUT_JOINT_CONSTRAINT NAME="Hinge_force" JOINT="/Arm/Hinge_jnt" SIGNAL_TYPE="FORCE"/>
  <OUTPUT_FE NAME="Bar_energy" FE_MODEL="/Arm/Bar_fem" ELEMENT_STRESS="ON"/>
</MADYMO>
