// Bad input: the contract (docs/bad-input.md). Every deck under tests/malformed/ is run
// through the real binary as `occusim check <deck>`: exit code 2 exactly, exactly one line
// on stderr (no crash, no assertion, no library noise), nothing on stdout, the line starting
// with the `file:line:` a person must edit and naming the keyword, the attribute, what is
// wrong and, for misspellings, the closest valid names.
//
// Adding a case is one line in kCases (and the deck file). docs/bad-input.md lists every
// case with its message; regenerate it with scripts/bad-input-doc.sh after a change.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

const fs::path kMalformed = fs::path(OCC_TEST_DATA) / "malformed";

struct Result {
    int exit_code = -1;        // -1: killed by a signal or hung
    std::string out, err;
    std::string how;           // "" normal exit, else what went wrong
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs the occusim binary with `args` in directory `cwd`; stdout and stderr are captured in
// files (no pipe can fill up). Kills it after `timeout` (a hang is a bug too).
Result run_occusim(const std::vector<std::string>& args, const fs::path& cwd,
                   std::chrono::seconds timeout = std::chrono::seconds(30)) {
    static int counter = 0;
    fs::path tmp = fs::temp_directory_path() /
                   ("occ_malformed_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(tmp);
    std::string out_path = (tmp / "stdout").string(), err_path = (tmp / "stderr").string();

    std::vector<std::string> argv_s{OCC_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    pid_t pid = 0;
    Result r;
    int rc = posix_spawn(&pid, OCC_BINARY, &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        r.how = "posix_spawn failed: " + std::string(std::strerror(rc));
        return r;
    }
    int status = 0;
    auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        pid_t w = ::waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            r.how = "hung (killed after " + std::to_string(timeout.count()) + " s)";
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (r.how.empty()) {
        if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
        else if (WIFSIGNALED(status)) r.how = "killed by signal " + std::to_string(WTERMSIG(status));
    }
    r.out = slurp(out_path);
    r.err = slurp(err_path);
    fs::remove_all(tmp);
    return r;
}

struct Case {
    const char* deck;                    // under tests/malformed/ (run from that directory)
    const char* file;                    // where the error is; nullptr: the deck itself
    int line;                            // expected line; 0: the message is about the file ("path: ...")
    std::vector<const char*> expect;     // substrings: keyword (and name), attribute, key phrase, did-you-mean
};

// clang-format off
const std::vector<Case> kCases = {
    // Keywords and attributes
    {"unknown_keyword.xml", nullptr, 5, {"unknown keyword BODY.RIGD inside SYSTEM.MODEL", "(did you mean \"BODY.RIGID\"?)"}},
    {"lowercase_keyword.xml", nullptr, 5, {"unknown keyword body.rigid", "(did you mean \"BODY.RIGID\"?)"}},
    {"misspelled_attribute.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": ", "unknown attribute CENTER_OF_GRAVITY", "(did you mean \"CENTRE_OF_GRAVITY\"?)"}},
    {"missing_required_attribute.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": ", "missing required attribute MASS", "[kg]"}},
    {"keyword_wrong_place.xml", nullptr, 6, {"CONTROL_OUTPUT is not allowed inside SYSTEM.MODEL", "it belongs in MADYMO"}},
    {"nested_root_element.xml", nullptr, 6, {"MADYMO_INCLUDE is not allowed inside SYSTEM.MODEL", "root element of an include file"}},
    {"bad_enum_value.xml", nullptr, 3, {"CONTROL_ANALYSIS.TIME: INT_MTH=\"RUNGE_KUTA\"", "expected one of EULER RUNGE_KUTTA", "(did you mean \"RUNGE_KUTTA\"?)"}},
    {"bad_enum_with_suggestion.xml", nullptr, 9, {"INITIAL.JOINT_STATUS STATUS=\"LOCKED\"", "expected one of FREE LOCK", "(did you mean \"LOCK\"?)"}},
    {"text_in_element.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": ", "unexpected text content"}},
    // a load case's root-level INITIAL.* names an included system's joint by its path
    {"root_initial_plain_joint_name.xml", nullptr, 7, {"INITIAL.JOINT_STATUS", "JOINT=\"Hinge_jnt\"", "no such joint in the deck", "did you mean \"/Rig/Hinge_jnt\"?"}},
    {"compensate_fe_heavier_than_target.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\" COMPENSATE=\"ON\"", "cannot be compensated", "7.8 kg", "MASS is 1 kg"}},
    {"encrypted_block.xml", nullptr, 6, {"FE_MODEL.ENCRYPTED", "encrypted deck content cannot be read"}},
    // Finite elements: the message points at the table row, the material or the support.
    {"fe_element_unknown_node.xml", nullptr, 23, {"TABLE TYPE=\"ELEMENT.HEXA8\" row 1", "node 99 (N8) is not in the COORDINATE.CARTESIAN table", "\"Pad_fem\""}},
    {"fe_element_property_mismatch.xml", nullptr, 23, {"a QUAD4 element needs PROPERTY.MEM4 or PROPERTY.SHELL4", "the part has PROPERTY.SOLID8"}},
    {"fe_element_inside_out.xml", nullptr, 23, {"element 1 of PART \"Pad_prt\"", "starts with volume -0.001", "inside out"}},
    {"fe_rigid_part_unsupported.xml", nullptr, 27, {"PART \"Pad_prt\": node 5 of element 1 is not supported", "add it to a SUPPORT"}},
    {"fe_isolin_nu_half.xml", nullptr, 25, {"MATERIAL.ISOLIN", "NU = 0.5 must lie in (-1, 0.5)"}},
    {"fe_mooney_rivlin_nu_outside_b30.xml", nullptr, 25, {"MATERIAL.MOONEY_RIVLIN", "NU = 0.3 must lie in (0.460, 0.499)", "B.30"}},
    {"fe_max_step_below_min_step.xml", nullptr, 10, {"CONTROL_FE_TIME_STEP", "MAX_STEP", "must not be below MIN_STEP (1e-05 s)"}},
    {"fe_foam_curve_not_monotone.xml", nullptr, 35, {"MATERIAL.FOAM", "LOAD_FUNC", "must not decrease", "(-0.5, -100000) to (-0.2, -150000)"}},
    // Contact
    {"contact_unknown_surface.xml", nullptr, 28, {"CONTACT.MB_MB \"Drop\"", "SLAVE_SURFACE", "Shell"}},
    {"contact_char_not_monotone.xml", nullptr, 19, {"CHARACTERISTIC.CONTACT", "LOAD_FUNC", "must not fall", "XI=0.01 YI=1000 to row 3"}},
    {"contact_two_planes.xml", nullptr, 29, {"CONTACT.MB_MB \"Drop\"", "are both planes"}},
    {"contact_no_characteristic.xml", nullptr, 28, {"no contact characteristic for the pair", "CONTACT_FORCE.CHAR"}},
    {"contact_char_is_load.xml", nullptr, 29, {"CONTACT_FORCE.CHAR", "needs a CHARACTERISTIC.CONTACT"}},
    {"contact_combined_hysteresis.xml", nullptr, 29, {"CONTACT_TYPE=\"COMBINED\"", "elastic characteristics", "has a HYS_MODEL"}},
    {"contact_friction_twice.xml", nullptr, 28, {"CONTACT.MB_MB \"Drop\"", "FRIC_FUNC", "not both"}},
    {"contact_fe_slave_not_group.xml", nullptr, 41, {"CONTACT.MB_FE \"Hit\"", "SLAVE_SURFACE", "no such group", "is a surface"}},
    {"contact_fe_master_is_group.xml", nullptr, 41, {"MASTER_SURFACE", "the FE group is the slave", "CONTACT.FE_FE"}},
    {"contact_fe_combined.xml", nullptr, 42, {"CONTACT_TYPE=\"COMBINED\"", "CONTACT.MB_MB only"}},
    {"contact_fe_bare_node_penalty.xml", nullptr, 41, {"node 1 of GROUP_FE", "no stiffness of its own", "FORCE characteristic"}},
    {"contact_two_cylinders.xml", nullptr, 22, {"CONTACT.MB_MB \"Probe_to_pole\"", "SLAVE_SURFACE", "both cylinders", "SURFACE.ELLIPSOID"}},
    {"contact_stress_on_a_cylinder.xml", nullptr, 41, {"CONTACT.MB_MB \"Drop\"", "is a STRESS", "is a cylinder", "CONTACT_MODEL=\"FORCE\""}},
    {"cylinder_without_frame.xml", nullptr, 7, {"SURFACE.CYLINDER \"Face\"", "CRDSYS_OBJECT_1.MB", "BODY="}},
    {"contact_stress_between_bodies.xml", nullptr, 41, {"CONTACT.MB_MB \"Drop\"", "is a STRESS", "has DEGREE 4", "CONTACT_MODEL=\"FORCE\""}},
    {"contact_fe_fe_master_no_segments.xml", nullptr, 42, {"CONTACT.FE_FE \"Fold\"", "has no segments", "a master needs a surface"}},
    {"contact_fe_fe_slave_is_surface.xml", nullptr, 41, {"CONTACT.FE_FE \"Fold\"", "SLAVE_SURFACE", "is a surface"}},
    {"contact_fe_fe_moebius.xml", nullptr, 33, {"GROUP_FE \"Strip_grp\"", "cannot be oriented", "Moebius"}},
    {"fe_node_supported_twice.xml", nullptr, 29, {"SUPPORT \"Pad2_sup\": node 4 is already supported", "fe_node_supported_twice.xml:28", "one body"}},
    {"fe_shell_with_mooney_rivlin.xml", nullptr, 26, {"(SHELL4)", "has no plane-stress (shell, membrane) kernel"}},
    {"fe_rigid_element_two_bodies.xml", nullptr, 35, {"RIGID_ELEMENT \"Pad_rig\": node 1 is supported on BODY \"Arm_bod\"", "node 7 on BODY \"Hand_bod\"", "fe_rigid_element_two_bodies.xml:33", "moves with one body"}},
    {"fe_rigid_element_no_mass.xml", nullptr, 25, {"RIGID_ELEMENT \"Ghost_rig\": its 8 nodes have no mass", "needs mass"}},
    {"fe_rigid_element_on_a_line.xml", nullptr, 21, {"RIGID_ELEMENT \"Rod_rig\": its nodes with mass lie on one line", "inertia about every axis"}},
    {"fe_rigid_element_unknown_group.xml", nullptr, 21, {"RIGID_ELEMENT \"Rod_rig\": GROUP_LIST=\"Rod_gpr\"", "no such group", "(did you mean \"Rod_grp\"?)"}},
    {"fe_element_stress_null_part.xml", nullptr, 31, {"OUTPUT_FE \"Skin_stress\"", "PART_LIST", "PART \"Skin_prt\" has MATERIAL.NULL", "ELEMENT_STRESS=ON has nothing to write", "leave it out of PART_LIST"}},
    // Numbers and expressions
    {"bad_number.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": MASS=\"1,5\"", "unexpected ','"}},
    {"bad_expression.xml", nullptr, 6, {"MASS=\"#M*(1+0.5\"", "missing ')'"}},
    {"unknown_function.xml", nullptr, 5, {"MASS=\"sqr(4)\"", "unknown function 'sqr'"}},
    {"division_by_zero.xml", nullptr, 5, {"MASS=\"1/(2-2)\"", "division by zero"}},
    {"huge_number.xml", nullptr, 5, {"MASS=\"1e999\"", "number out of range"}},
    {"huge_product.xml", nullptr, 5, {"MASS=\"1e300*1e300\"", "not a finite number"}},
    {"nan_number.xml", nullptr, 5, {"MASS=\"NaN\"", "finite number"}},
    {"infinity_number.xml", nullptr, 5, {"MASS=\"inf\"", "finite number"}},
    {"nan_from_function.xml", nullptr, 5, {"INERTIA=\"sqrt(-0.1) 0.1 0.1 0 0 0\"", "sqrt is undefined"}},
    {"negative_mass.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": MASS=\"-2.5\"", "must not be negative (got -2.5)"}},
    {"zero_mass_free_body.xml", nullptr, 4, {"BODY.RIGID \"B\": MASS=\"0\"", "must be positive"}},
    {"id_not_integer.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": ID=\"1.5\"", "expected an integer"}},
    {"wrong_vector_length.xml", nullptr, 5, {"INERTIA=\"0.1 0.1 0.1 0 0\"", "expected 6 values", "got 5"}},
    {"wrapped_vector_wrong_length.xml", nullptr, 5, {"INERTIA=\"0.1 0.1 0.1 0 0 0 0\"", "expected 6 values", "got 7"}},
    // Defines
    {"undefined_define.xml", nullptr, 6, {"MASS=\"#ARM_MAS\"", "undefined #ARM_MAS", "(did you mean #ARM_MASS?)"}},
    {"vector_define_as_scalar.xml", nullptr, 6, {"MASS=\"#I\"", "#I holds 6 values"}},
    {"define_redefined.xml", nullptr, 4, {"DEFINE: VAR_NAME=\"T_END\"", "already defined at define_redefined.xml:3", "REDEFINE="}},
    {"define_refers_to_itself.xml", nullptr, 3, {"DEFINE: VALUE=\"#T_END*2\"", "defined in terms of itself (#T_END -> #T_END)"}},
    {"define_cycle.xml", nullptr, 4, {"DEFINE: VALUE=\"#A-1\"", "defined in terms of itself (#A -> #B -> #A)"}},
    {"define_without_value.xml", nullptr, 3, {"DEFINE: ", "missing required attribute VALUE"}},
    // Names, ids and references
    {"duplicate_id.xml", nullptr, 6, {"BODY.RIGID \"Lower_bod\": ID=\"1\"", "duplicate id", "duplicate_id.xml:5"}},
    {"duplicate_name.xml", nullptr, 6, {"BODY.RIGID \"Arm_bod\": NAME=\"Arm_bod\"", "duplicate name", "duplicate_name.xml:5"}},
    {"name_is_number.xml", nullptr, 5, {"NAME=\"42\"", "must not be a plain number"}},
    {"name_with_slash.xml", nullptr, 5, {"NAME=\"Arm/bod\"", "must not contain '/'"}},
    {"unknown_reference.xml", nullptr, 7, {"JOINT.REVO \"Hinge_jnt\": CRDSYS_OBJECT_2.MB BODY=\"Arm_bd\"", "no such body in system \"Arm\"", "(did you mean \"Arm_bod\"?)"}},
    {"reference_to_wrong_family.xml", nullptr, 7, {"CRDSYS_OBJECT_2.MB BODY=\"Hinge_jnt\"", "no such body", "\"Hinge_jnt\" is a joint (JOINT.REVO, reference_to_wrong_family.xml:6)"}},
    {"ref_list_unknown_system.xml", nullptr, 4, {"LOAD.SYSTEM_ACC \"Gravity\": SYSTEM_LIST=\"Arm Leg\"", "\"Leg\": no such system"}},
    {"reference_nonexistent_system.xml", nullptr, 6, {"INITIAL.JOINT_POS JOINT=\"/Nope/Hinge_jnt\"", "no system or FE model \"Nope\""}},
    {"reference_above_top.xml", nullptr, 6, {"INITIAL.JOINT_POS JOINT=\"../../Arm/Hinge_jnt\"", "'../' goes above the top of the deck"}},
    {"reference_empty_path_segment.xml", nullptr, 6, {"INITIAL.JOINT_POS JOINT=\"/Arm/\"", "empty name in the path"}},
    // Tables and functions
    {"table_wrong_header.xml", nullptr, 6, {"TABLE TYPE=\"XY_PAIR\"", "header | X Y | does not match", "| XI YI |"}},
    {"table_without_header.xml", nullptr, 6, {"TABLE TYPE=\"XY_PAIR\"", "the first line must be the header | XI YI |"}},
    {"table_row_too_few_values.xml", nullptr, 8, {"TABLE TYPE=\"XY_PAIR\"", "row has 1 value;", "names 2"}},
    {"table_bad_value.xml", nullptr, 8, {"TABLE TYPE=\"XY_PAIR\"", "column YI", "unknown name 'O'"}},
    {"empty_table.xml", nullptr, 5, {"FUNCTION.XY \"Ramp_fun\": TABLE", "empty table"}},
    {"unknown_table_type.xml", nullptr, 5, {"TABLE TYPE=\"XY_PAIRS\"", "unknown table type", "(did you mean \"XY_PAIR\"?)"}},
    {"table_type_in_wrong_place.xml", nullptr, 5, {"TABLE TYPE=\"COORDINATE.CARTESIAN\"", "belongs in FE_MODEL, not in FUNCTION.XY"}},
    {"function_without_table.xml", nullptr, 4, {"FUNCTION.XY \"Ramp_fun\": ", "needs a <TABLE TYPE=\"XY_PAIR\"> child"}},
    {"function_xi_not_increasing.xml", nullptr, 9, {"FUNCTION.XY \"Ramp_fun\": ", "XI must increase strictly", "row 3 has XI=0.01 after 0.02"}},
    // Model checks: inertia, joints, initial conditions, motions, outputs
    {"inertia_not_positive_definite.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": INERTIA=\"0.1 0.1 0.1 0.2 0 0\"", "must be positive definite"}},
    {"inertia_triangle_inequality.xml", nullptr, 5, {"BODY.RIGID \"Arm_bod\": INERTIA=\"0.1 0.1 0.3 0 0 0\"", "triangle inequality"}},
    {"orientation_not_rotation.xml", nullptr, 5, {"ORIENTATION.MATRIX \"Skew_ori\": MATRIX=\"1 0 0 0 2 0 0 0 1\"", "not a rotation"}},
    {"orientation_zero_axis.xml", nullptr, 5, {"ORIENTATION.VECTOR \"Tilt_ori\": AXIS=\"0 0 0\"", "must not be zero"}},
    {"joint_parent_is_child.xml", nullptr, 8, {"JOINT.SPHE \"Wrist_jnt\": CRDSYS_OBJECT_2.MB BODY=\"Arm_bod\"", "parent and child are the same body"}},
    {"body_child_of_two_joints.xml", nullptr, 10, {"JOINT.REVO \"Hinge_jnt\": CRDSYS_OBJECT_2.MB BODY=\"Arm_bod\"", "already the child of JOINT.FREE \"Free_jnt\" (body_child_of_two_joints.xml:6)"}},
    {"body_without_joint.xml", nullptr, 6, {"BODY.RIGID \"Hand_bod\": ", "the body has no joint"}},
    {"closed_joint_loop.xml", nullptr, 8, {"JOINT.REVO \"Wrist_jnt\": ", "closed loop"}},
    {"joint_without_crdsys_object_2.xml", nullptr, 7, {"JOINT.REVO \"Wrist_jnt\": ", "needs a CRDSYS_OBJECT_2.MB child"}},
    {"two_crdsys_object_2.xml", nullptr, 10, {"JOINT.REVO \"Wrist_jnt\": CRDSYS_OBJECT_2.MB", "only one CRDSYS_OBJECT_2.MB", "two_crdsys_object_2.xml:9"}},
    {"joint_coordinate_not_in_type.xml", nullptr, 6, {"INITIAL.JOINT_POS R2=\"0.1\"", "JOINT.REVO \"Hinge_jnt\" has coordinates R1", "R2 is not one of them"}},
    {"joint_velocity_not_in_type.xml", nullptr, 6, {"INITIAL.JOINT_VEL V2=\"2\"", "JOINT.REVO \"Hinge_jnt\" has one coordinate (R1)", "only V1 applies"}},
    {"motion_on_locked_joint.xml", nullptr, 10, {"MOTION.JOINT_POS JOINT=\"Hinge_jnt\"", "locked by INITIAL.JOINT_STATUS"}},
    {"motion_dof_not_in_type.xml", nullptr, 9, {"MOTION.JOINT_POS DOF=\"D1\"", "D1 is not one of them"}},
    {"motion_twice_on_one_coordinate.xml", nullptr, 10, {"MOTION.JOINT_VEL DOF=\"R1\"", "already prescribed by another MOTION"}},
    {"output_named_time.xml", nullptr, 4, {"OUTPUT_JOINT_DOF \"time\": NAME=\"time\"", "reserved"}},
    {"output_body_without_point.xml", nullptr, 4, {"OUTPUT_BODY \"Arm_acc\": ", "needs a CRDSYS_OBJECT_1.MB child"}},
    // Multibody: restraints, stops, point loads, relative outputs
    {"joint_wrong_child.xml", nullptr, 7, {"POINT_OBJECT_1.MB is not allowed inside JOINT.REVO", "RESTRAINT.KELVIN"}},
    {"restraint_on_locked_joint.xml", nullptr, 14, {"RESTRAINT.JOINT \"Hinge_res\": JOINT=\"Hinge_jnt\"", "locked by INITIAL.JOINT_STATUS", "restraint_on_locked_joint.xml:13"}},
    {"restraint_coordinate_not_in_joint.xml", nullptr, 13, {"RESTRAINT.JOINT \"Hinge_res\": Q2_CHAR=\"Stiff_chr\"", "has 1 coordinate (R1)", "which it does not have"}},
    {"characteristic_not_monotone.xml", nullptr, 12, {"CHARACTERISTIC.LOAD \"Bumpy_chr\": LOAD_FUNC=\"Bumpy_fun\"", "non-decreasing loading function", "characteristic_not_monotone.xml:7"}},
    {"characteristic_unload_not_increasing.xml", nullptr, 11, {"CHARACTERISTIC.LOAD \"Flat_chr\": UNLOAD_FUNC=\"Flat_fun\"", "strictly increasing unloading function"}},
    {"kelvin_both_ends_same_point.xml", nullptr, 11, {"RESTRAINT.KELVIN \"Spring_kel\": POINT_OBJECT_2.MB", "both ends are the same point", "kelvin_both_ends_same_point.xml:10"}},
    {"sixdof_coupling_translation_rotation.xml", nullptr, 14, {"RESTRAINT.SIX_DOF \"Neck_res\": COMP_SIX_DOF COUPLING_DOF=\"R1\"", "couples a translation with a rotation"}},
    {"stop_min_not_below_max.xml", nullptr, 13, {"RESTRAINT.JOINT_STOP \"Hinge_stop\": MAX=\"-0.5\"", "must be greater than MIN=\"0.5\""}},
    {"stop_dof_not_in_joint.xml", nullptr, 13, {"RESTRAINT.JOINT_STOP \"Hinge_stop\": DOF=\"D1\"", "has coordinates R1", "D1 is not one of them"}},
    {"stop_without_limits.xml", nullptr, 13, {"RESTRAINT.JOINT_STOP \"Hinge_stop\": ", "needs MIN or MAX"}},
    {"stop_characteristic_decreasing.xml", nullptr, 14, {"RESTRAINT.JOINT_STOP \"Hinge_stop\": CHAR=\"Soft_chr\"", "must not decrease", "stop_characteristic_decreasing.xml:12"}},
    {"point_load_unknown_body.xml", nullptr, 13, {"LOAD.POINT \"Push_load\": POINT_OBJECT_1.MB BODY=\"Arm_bdy\"", "no such body", "(did you mean \"Arm_bod\"?)"}},
    {"point_load_on_reference_space.xml", nullptr, 13, {"LOAD.POINT \"Push_load\": POINT_OBJECT_1.MB BODY", "must be on a body"}},
    {"point_load_without_function.xml", nullptr, 9, {"LOAD.POINT \"Push_load\": ", "needs at least one of FX_FUNC"}},
    {"cardan_missing_crdsys.xml", nullptr, 15, {"RESTRAINT.CARDAN \"Twist_res\": CRDSYS_2=\"Arm_crs\"", "no such crdsys object", "(did you mean \"Arm_crd\"?)"}},
    {"cardan_same_body.xml", nullptr, 15, {"RESTRAINT.CARDAN \"Twist_res\": CRDSYS_2=\"Tip_crd\"", "same body", "cardan_same_body.xml:13"}},
    {"point_restraint_without_second_point.xml", nullptr, 13, {"RESTRAINT.POINT \"Hold_res\": ", "needs a POINT_OBJECT_2.MB child"}},
    {"output_body_rel_without_frame.xml", nullptr, 10, {"OUTPUT_BODY_REL \"Rib_defl\": ", "needs a CRDSYS_OBJECT_1.MB child"}},
    // Analysis control
    {"negative_time_step.xml", nullptr, 3, {"CONTROL_ANALYSIS.TIME: TIME_STEP=\"-1e-4\"", "must be positive (got -0.0001)"}},
    {"zero_time_step.xml", nullptr, 3, {"CONTROL_ANALYSIS.TIME: TIME_STEP=\"0\"", "must be positive"}},
    {"time_end_before_start.xml", nullptr, 3, {"CONTROL_ANALYSIS.TIME: TIME_END=\"0.1\"", "must be later than TIME_START (0.2 s)"}},
    {"time_step_longer_than_run.xml", nullptr, 3, {"CONTROL_ANALYSIS.TIME: TIME_STEP=\"0.5\"", "longer than the simulated interval"}},
    {"output_interval_shorter_than_step.xml", nullptr, 4, {"CONTROL_OUTPUT: TIME_STEP=\"1e-5\"", "shorter than the analysis time step"}},
    {"missing_control_analysis.xml", nullptr, 2, {"MADYMO: ", "no CONTROL_ANALYSIS.TIME"}},
    {"duplicate_control_analysis.xml", nullptr, 4, {"CONTROL_ANALYSIS.TIME: ", "only one CONTROL_ANALYSIS.TIME", "duplicate_control_analysis.xml:3"}},
    // Includes
    {"include_cycle.xml", "include/cycle_b.xml", 5, {"INCLUDE: FILE=\"cycle_a.xml\"", "include cycle: cycle_a.xml -> cycle_b.xml -> cycle_a.xml"}},
    {"missing_include_file.xml", nullptr, 5, {"INCLUDE: FILE=\"include/arm bodies.xml\"", "cannot read include file", "No such file or directory"}},
    {"include_without_file.xml", nullptr, 4, {"INCLUDE: ", "unknown attribute FLIE", "(did you mean \"FILE\"?)"}},
    {"include_root_is_madymo.xml", "include/root_madymo.xml", 3, {"root element is <MADYMO>, expected <MADYMO_INCLUDE>"}},
    {"error_inside_include.xml", "include/bad_body.xml", 4, {"BODY.RIGID \"Arm_bod\": MASS=\"-1\"", "must not be negative"}},
    // Files that are not decks
    {"empty_file.xml", nullptr, 1, {"the file is empty"}},
    {"blank_file.xml", nullptr, 1, {"the file is empty"}},
    {"not_xml.xml", nullptr, 1, {"not XML", "'time,force'"}},
    {"binary_garbage.xml", nullptr, 1, {"not a text file", "control byte 0x1f"}},
    {"hdf5_file_as_deck.xml", nullptr, 1, {"this is an HDF5 file", "not a deck"}},
    {"truncated_file.xml", nullptr, 7, {"CRDSYS_OBJECT_2.MB: ", "the file ends in the middle of an element", "truncated"}},
    {"truncated_after_element.xml", nullptr, 4, {"the file ends before </MADYMO>", "truncated"}},
    {"attribute_without_quotes.xml", nullptr, 5, {"BODY.RIGID: ", "values must be quoted"}},
    {"mismatched_end_tag.xml", nullptr, 5, {"BODY.RIGID: ", "closed by the wrong end tag"}},
    {"unterminated_comment.xml", nullptr, 5, {"unterminated comment"}},
    {"nested_too_deeply.xml", nullptr, 3, {"nested more than 100 levels"}},
    {"root_not_madymo.xml", nullptr, 2, {"root element is <DECK>, expected <MADYMO>"}},
    {"deck_is_include_file.xml", nullptr, 2, {"root element is <MADYMO_INCLUDE>, expected <MADYMO>", "INCLUDE it from a deck"}},
    {"two_root_elements.xml", nullptr, 5, {"<MADYMO> after the end of <MADYMO>", "one root element"}},
    {"include", nullptr, 0, {"cannot read deck", "it is a directory"}},
    {"no_such_deck.xml", nullptr, 0, {"cannot read deck", "No such file or directory"}},
};
// clang-format on

std::string printable(const std::string& s) {
    std::string o;
    for (char c : s) o += c == '\n' ? std::string("\\n") : std::string(1, c);
    return o;
}

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, ExitsTwoWithOneLineNamingFileLineKeywordAndProblem) {
    const Case& c = GetParam();
    Result r = run_occusim({"check", c.deck}, kMalformed);
    ASSERT_EQ(r.how, "") << c.deck << ": stderr: " << r.err;
    EXPECT_EQ(r.exit_code, 2) << c.deck << ": stderr: " << r.err;
    EXPECT_EQ(r.out, "") << c.deck << ": nothing goes to stdout for a bad deck";
    ASSERT_FALSE(r.err.empty()) << c.deck;
    EXPECT_EQ(r.err.back(), '\n') << c.deck;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.deck << ": stderr must be one line: " << printable(r.err);
    std::string where = std::string(c.file ? c.file : c.deck) + ":" + (c.line ? std::to_string(c.line) + ":" : "") + " ";
    EXPECT_EQ(r.err.rfind(where, 0), 0u) << c.deck << ": expected the message to start with '" << where << "', got: " << r.err;
    for (const char* s : c.expect)
        EXPECT_NE(r.err.find(s), std::string::npos) << c.deck << ": expected '" << s << "' in: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    std::string n = fs::path(info.param.deck).stem().string();
    for (auto& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Decks, Malformed, ::testing::ValuesIn(kCases), case_name);

// Every deck file in tests/malformed/ (not the include fragments) has a case in the table.
TEST(MalformedTable, CoversEveryDeckFileAndHasTheIssueMinimum) {
    std::vector<std::string> listed;
    for (const auto& c : kCases) listed.push_back(c.deck);
    for (const auto& e : fs::directory_iterator(kMalformed)) {
        if (e.path().extension() != ".xml") continue;
        std::string name = e.path().filename().string();
        EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end()) << name << " has no line in kCases";
    }
    EXPECT_GE(kCases.size(), 45u);
}

// docs/bad-input.md lists every case with the message it gives (written by
// scripts/bad-input-doc.sh from this table). OCC_BAD_INPUT_TABLE=<file> writes the rows.
TEST(MalformedTable, DocumentedMessagesAreTheCurrentOnes) {
    std::string doc = slurp(fs::path(OCC_SOURCE_DIR) / "docs" / "bad-input.md");
    const char* out_path = std::getenv("OCC_BAD_INPUT_TABLE");
    std::ofstream out;
    if (out_path) out.open(out_path);
    for (const auto& c : kCases) {
        Result r = run_occusim({"check", c.deck}, kMalformed);
        std::string msg = r.err;
        while (!msg.empty() && msg.back() == '\n') msg.pop_back();
        std::string cell;
        for (char ch : msg) cell += ch == '|' ? std::string("\\|") : std::string(1, ch);
        std::string row = "| `" + std::string(c.deck) + "` | `" + cell + "` |";
        if (out_path) out << row << "\n";
        else
            EXPECT_NE(doc.find(row), std::string::npos)
                << "docs/bad-input.md does not list the current message of " << c.deck
                << "; regenerate it with scripts/bad-input-doc.sh. Current: " << row;
    }
}

// The command line: bad arguments are exit 2 as well; --help is not an error.
TEST(CommandLine, ArgumentErrorsExitTwoAndHelpExitsZero) {
    const fs::path deck = fs::path(OCC_SOURCE_DIR) / "decks" / "examples" / "pendulum.xml";
    struct Args {
        std::vector<std::string> args;
        int code;
        const char* says;                // in stderr (errors) or stdout (help)
    };
    const std::vector<Args> cases = {
        {{}, 2, "subcommand"},
        {{"frobnicate"}, 2, ""},
        {{"frobnicate", deck.string()}, 2, ""},
        {{"check"}, 2, "DECK is required"},
        {{"check", deck.string(), "extra.xml"}, 2, ""},
        {{"check", "--no-such-option", deck.string()}, 2, "no-such-option"},
        {{"run", deck.string(), "--threads", "0"}, 2, "--threads"},
        {{"run", deck.string(), "--threads", "two"}, 2, "--threads"},
        {{"run", deck.string(), "--end-time", "-1"}, 2, "--end-time"},
        {{"check", "--help"}, 0, "DECK"},
        {{"run", "--help"}, 0, "--threads"},
        {{"--help"}, 0, "check"},
    };
    for (const auto& a : cases) {
        std::string shown;
        for (const auto& s : a.args) shown += " " + s;
        Result r = run_occusim(a.args, fs::temp_directory_path());
        ASSERT_EQ(r.how, "") << "occusim" << shown;
        EXPECT_EQ(r.exit_code, a.code) << "occusim" << shown << "\nstdout: " << r.out << "\nstderr: " << r.err;
        const std::string& text = a.code == 0 ? r.out : r.err;
        EXPECT_NE(text.find(a.says), std::string::npos) << "occusim" << shown << ": expected '" << a.says << "' in: " << text;
        EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    }
}

}  // namespace
