#pragma once
// The compiled Model: immutable, SI units, every reference resolved to an index, flat
// arrays. Nothing in the time loop looks anything up by name (design.md). Compiled from a
// Deck by solver/model/compile.hpp; stepped by the solver with a separate State.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

#include "parser/deck.hpp"
#include "solver/fe/fe_model.hpp"
#include "solver/model/function.hpp"

namespace occ::solver {

enum class IntegrationMethod { Euler, RungeKutta4 };

struct Control {
    double time_start = 0;
    double time_end = 0;
    double time_step = 0;
    IntegrationMethod method = IntegrationMethod::Euler;
    double output_step = 0;          // time histories
    double output_step_ani = 0;      // kinematics
};

// A coordinate frame: origin and axes (columns of rot) expressed in the owner's frame.
struct Frame {
    Vec3 origin = Vec3::Zero();
    Mat3 rot = Mat3::Identity();
};

// Mass, centre of gravity (body frame) and inertia about it (body-frame axes).
struct MassProperties {
    double mass = 0;
    Vec3 com = Vec3::Zero();
    Mat3 inertia = Mat3::Zero();
};

// a + sign b (sign -1: b taken out of a), each about its own centre of gravity, one frame.
MassProperties combine(const MassProperties& a, const MassProperties& b, double sign);
// Inertia about the frame's origin of a mass distribution given about its centre of gravity.
Mat3 about_origin(const MassProperties& p);

struct Body {
    std::string name;            // path, e.g. "/Pendulum/Arm"
    int system = 0;
    // What the kernel moves: the body with the FE nodes supported on it (fe below).
    double mass = 0;
    Vec3 com = Vec3::Zero();     // centre of gravity in the body frame
    Mat3 inertia = Mat3::Zero(); // about the centre of gravity, body-frame axes
    // Inertia compensation (thesis 3.3.1, deck-dialect.md COMPENSATE): own + fe = what the
    // kernel moves; own + fe + fe_attached = the segment. COMPENSATE=ON: the deck gives the
    // segment (the target) and own is what remains.
    bool compensate = false;
    MassProperties own, fe;      // fe: point masses of the supported nodes (and rigid parts)
    MassProperties fe_attached;  // the free nodes of its partly supported parts (they move on their own)
    MassProperties target;       // COMPENSATE=ON: the deck's values, the segment's
    parser::SourceLoc loc;
};

enum class JointType { Free, Brac, Sphe, Revo, Tran, Cyli, Univ, Plan };

// Degrees of freedom per type (deck-dialect.md "Joint conventions"); index into D1..R3.
enum Dof { D1 = 0, D2, D3, R1, R2, R3 };
const std::vector<Dof>& joint_dofs(JointType type);
const char* joint_type_keyword(JointType type);
const char* dof_name(int dof);

struct Joint {
    std::string name;
    JointType type = JointType::Free;
    int system = 0;
    int parent = -1;             // body index; -1: the reference space
    int child = -1;              // body index
    Frame parent_frame;          // in the parent body frame (reference space if parent = -1)
    Frame child_frame;           // in the child body frame
    std::array<double, 6> q0{};  // initial coordinates by Dof (only the type's are used)
    std::array<double, 6> v0{};  // initial velocities as INITIAL.JOINT_VEL V1..V6
    bool locked = false;
    parser::SourceLoc loc;
};

enum class MotionKind { Position, Velocity, Acceleration };
struct Motion {
    int joint = -1;
    int dof = 0;                 // Dof
    MotionKind kind = MotionKind::Position;
    int function = -1;
    parser::SourceLoc loc;
};

struct SystemAcceleration {      // LOAD.SYSTEM_ACC
    std::array<int, 3> function{-1, -1, -1};   // X Y Z; -1 none
    std::vector<int> systems;
};

struct System {
    std::string name;
    std::vector<int> bodies;     // indices into Model::bodies, parents before children
    std::vector<int> joints;     // indices into Model::joints, in tree order
};

enum class BodySignal { LinAcc, LinVel, LinDisp, LinPos, AngAcc, AngVel, AngPos };
enum class OutputFrame { RefSpace, Body };

struct BodyOutput {
    std::string name;
    int body = -1;               // -1: a point fixed in the reference space
    Vec3 point = Vec3::Zero();   // in the body frame
    BodySignal signal = BodySignal::LinAcc;
    OutputFrame frame = OutputFrame::RefSpace;
    std::string filter;          // "" or CFC60 ... FIR100 (applied in post-processing)
    parser::SourceLoc loc;
};

enum class JointSignal { Position, Velocity, Acceleration };
struct JointDofOutput {
    std::string name;
    int joint = -1;
    JointSignal signal = JointSignal::Position;
    parser::SourceLoc loc;
};

struct JointConstraintOutput {   // a load cell: what the joint transmits
    std::string name;
    int joint = -1;
    bool torque = false;         // FORCE (N) or TORQUE (N*m)
    bool on_child = true;        // SELECT_OBJECT: the load acting on the child, or on the parent
    std::string filter;
    parser::SourceLoc loc;
};

// CHARACTERISTIC.LOAD: load against deflection (docs/theory-restraints.md section 1). The
// loading and unloading functions are kept per side of the deflection: side 0 the deck's
// functions (deflection >= 0), side 1 their reflections y -> -f(-y) (deflection < 0, as a
// positive deflection), so that the hysteresis logic is written once, for one side.
enum class Hysteresis { None, Shifted /* HYS_MODEL 1 */, Slope /* HYS_MODEL 2 */ };
struct Characteristic {
    std::string name;
    bool contact = false;                     // CHARACTERISTIC.CONTACT (load against penetration)
    bool stress = false;                      // CONTACT_MODEL=STRESS: Pa against penetration (FE contacts: x the node's area)
    std::array<FunctionXY, 2> load, unload;   // by side; unload empty when not given
    bool has_unload = false;
    Hysteresis hysteresis = Hysteresis::None;
    double hys_slope = 0;                     // HYS_MODEL 2 unloading stiffness
    double elastic_limit = 0;                 // ELAS_LIMIT (deflection, per side)
    double damp_coef = 0;                     // DAMP_COEF: force += damp_coef * rate
    int damp_function = -1;                   // DAMP_VEL_FUNC: force += f(rate); index into functions
    parser::SourceLoc loc;
};

// Joint: RESTRAINT.JOINT; JointStop: RESTRAINT.JOINT_STOP (a characteristic on the penetration
// of one joint coordinate beyond its range); Kelvin; SixDof; Cardan: RESTRAINT.CARDAN (the x-y-z
// angles between two frames); Point: RESTRAINT.POINT (three translations between two points).
enum class RestraintKind { Joint, Kelvin, SixDof, JointStop, Cardan, Point };

// One scalar restraint law: a characteristic (or a linear stiffness) on one deflection.
// Joint: the deck coordinate dof of the joint. SixDof: the relative coordinate dof of the
// joint's two frames; coupled_dof >= 0 makes it act on the resultant of dof and coupled_dof.
struct RestraintComponent {
    int dof = 0;                  // Dof (D1..R3)
    int coupled_dof = -1;         // SixDof COUPLING_DOF, -1 none
    bool damping = false;         // SixDof LOAD_TYPE DAMPING: the characteristic is a function of the rate
    int characteristic = -1;      // index into Model::characteristics; -1: linear `stiffness`
    double stiffness = 0;         // Kelvin STIFFNESS (N/m)
    double damp_coef = 0;         // Kelvin DAMP_COEF (N s/m), on top of the characteristic's
    // JointStop: the range [stop_min, stop_max] of the coordinate (+-inf: no limit on that
    // side); the characteristic acts on the penetration beyond it, damping only in contact.
    bool stop = false;
    double stop_min = 0, stop_max = 0;
    parser::SourceLoc loc;
};

struct Restraint {
    std::string name;             // path, e.g. "/Dummy/Neck_res"
    RestraintKind kind = RestraintKind::Joint;
    int joint = -1;               // Joint, SixDof
    // Kelvin: the two end points (body -1: fixed in the reference space), in the body frames.
    std::array<int, 2> body{-1, -1};
    std::array<Vec3, 2> point{Vec3::Zero(), Vec3::Zero()};
    double length0 = -1;          // LENGTH_0; < 0: the initial distance (resolved by the state)
    // Cardan: the two frames (CRDSYS_1, CRDSYS_2) in their bodies' frames (body[0], body[1]).
    std::array<Frame, 2> frame{};
    // Point: components along the axes of point 1's body (CRDSYS OBJECT_1), else the reference space's.
    bool body_axes = false;
    std::vector<RestraintComponent> components;
    parser::SourceLoc loc;
};

// LOAD.POINT: a force and a moment, functions of time, at a point of a body.
struct PointLoad {
    std::string name;
    int body = -1;
    Vec3 point = Vec3::Zero();                    // in the body frame
    std::array<int, 3> force{-1, -1, -1};         // FX_FUNC FY_FUNC FZ_FUNC (N); -1 none
    std::array<int, 3> moment{-1, -1, -1};        // MX_FUNC MY_FUNC MZ_FUNC (N m)
    bool body_axes = false;                       // CRDSYS OBJECT_1: components along the body axes
    parser::SourceLoc loc;
};

// OUTPUT_BODY_REL: point 2 (CRDSYS_OBJECT_2.MB) relative to frame 1 (CRDSYS_OBJECT_1.MB).
struct BodyRelOutput {
    std::string name;
    std::array<int, 2> body{-1, -1};              // -1: the reference space (frame 1 only)
    Frame frame1;                                 // in body[0]'s frame
    Vec3 point2 = Vec3::Zero();                   // in body[1]'s frame
    BodySignal signal = BodySignal::LinDisp;      // LinDisp LinVel LinPos LinAcc
    OutputFrame frame = OutputFrame::RefSpace;    // Body: components along frame 1's axes
    std::string filter;
    parser::SourceLoc loc;
};

struct RestraintOutput {          // OUTPUT_RESTRAINT
    std::string name;
    int restraint = -1;
    parser::SourceLoc loc;
};

// INJURY.* : evaluated at the end of a completed run from the recorded outputs, written
// to /injury (solver/injury.hpp).
enum class InjuryKind { Tti, Hic, Peak, Vc };
struct InjurySpec {
    std::string name;
    InjuryKind kind = InjuryKind::Peak;
    std::vector<std::string> outputs;   // TTI: upper rib, lower rib, T12; others: one
    std::string component = "RES";      // X Y Z RES
    double window = 0.015;              // HIC
    double chest_depth = 0, scale = 1;  // VC
    parser::SourceLoc loc;
};

struct FeOutput {                 // OUTPUT_FE: part energies, element stress on request
    std::string name;
    std::vector<int> parts;          // indices into Model::fe.parts
    bool element_stress = false;     // ELEMENT_STRESS=ON: /fe/<name>/<type> at the kinematics frames
    std::vector<int> stress_blocks;  // indices into Model::fe.blocks whose elements it writes (the
                                     // listed parts' blocks, rigid and NULL parts left out)
    parser::SourceLoc loc;
};

// Multibody contact surfaces (SURFACE.*), on a body or fixed in the reference space (body -1),
// given in the owner's frame.
enum class SurfaceKind { Ellipsoid, Plane, Cylinder };
struct Surface {
    std::string name;
    SurfaceKind kind = SurfaceKind::Ellipsoid;
    int body = -1;
    Frame frame;                  // ellipsoid, cylinder: centre and axes (CRDSYS_OBJECT_1.MB)
    Vec3 semi_axis = Vec3::Zero();
    int degree = 2;
    double radius = 0, half_length = 0;   // cylinder: along its local x
    Vec3 p1 = Vec3::Zero(), e1 = Vec3::Zero(), e2 = Vec3::Zero();   // plane: POINT_1, P2 - P1, P3 - P1
    int characteristic = -1;      // CHAR, -1 none
    parser::SourceLoc loc;
};

// A finite-element contact surface (CONTACT.MB_FE slave, CONTACT.FE_FE): the segments of a
// GROUP_FE (its shells and membranes, and the free faces of the FE model's solids whose nodes are
// all in the group) and the nodes that contact tests (the segments' nodes; a NODE_LIST group
// adds its listed nodes). Built by compile from fe::surface_segments (solver/fe/mesh_tools.hpp).
struct FeSurface {
    std::string name;                                 // the GROUP_FE path
    int fe_model = 0;
    std::vector<std::array<std::int32_t, 4>> segments;   // node indices, outward by the right-hand rule; [3] = -1: a triangle
    std::vector<std::int32_t> nodes;                  // sorted
    // per entry of `nodes`:
    std::vector<double> area;                         // tributary area of its segments (m^2; 0 for a bare node)
    std::vector<double> half_thickness;               // half the thickest shell or membrane at it (contact offset, m)
    // per node, the elements of its segments (block, element), [elem_first[i], elem_first[i + 1]):
    // their current stable steps give the node's penalty stiffness and its contact step bound
    std::vector<std::int32_t> elem_first, elem_block, elem_index;
    std::vector<std::int8_t> deformable;              // per node: 1 when one of its elements has stress and mass
    // per segment: its nodes' entries in `nodes` (-1 for a triangle's fourth), its element, and
    // half its thickness (shells and membranes: two-sided; 0: a solid's face, one-sided)
    std::vector<std::array<std::int32_t, 4>> segment_slots;
    std::vector<std::int32_t> segment_block, segment_element;
    std::vector<double> segment_half_thickness;
    // the edges of its solids' faces shared by exactly two of them (node indices, a < b) and
    // those two segments (edge-to-edge contact, CONTACT.FE_FE EDGE_TO_EDGE)
    std::vector<std::array<std::int32_t, 2>> edges, edge_segments;
    // per edge, the edges that share a node with it: edge_neighbours[edge_first[e] .. edge_first[e + 1])
    std::vector<std::int32_t> edge_first, edge_neighbours;
    parser::SourceLoc loc;
};

// CONTACT.MB_MB: every master surface against every slave surface of the contact (groups
// expanded), each pair with its characteristic (force against penetration).
// CONTACT.MB_FE: every master surface against every node of the slave FE surface; pair.slave
// is -1 and pair.characteristic -1 means the penalty stiffness of the slave's elements
// (solver/contact/contact_fe.hpp).
struct ContactPair {
    int master = -1, slave = -1;  // indices into Model::surfaces
    int characteristic = -1;      // a CHARACTERISTIC.CONTACT
};
// CONTACT.FE_FE: every node of the slave FE surface against the segments of the master
// (pairs empty; self contact when both are one group: a node never against its own segments).
enum class ContactKind { MbMb, MbFe, FeFe };
// INITIAL_TYPE: what a pair that penetrates at TIME_START does. None: it is pushed apart
// (contact from the start); Ignore: it is left out until it has separated once; Remove: its
// initial penetration is an offset subtracted from its penetration, which shrinks to the least
// penetration it reaches (so it touches at the initial depth, and normally once it separated).
enum class InitialPenetration { None, Ignore, Remove };
struct Contact {
    std::string name;
    ContactKind kind = ContactKind::MbMb;
    std::vector<ContactPair> pairs;
    int fe_slave = -1;            // MbFe, FeFe: index into Model::fe_surfaces
    int fe_master = -1;           // FeFe
    bool self = false;            // FeFe: master and slave are one surface
    bool edge_to_edge = false;    // FeFe: EDGE_TO_EDGE=ON, the solids' edges against each other too
    int characteristic = -1;      // FeFe: CONTACT_FORCE.CHAR CHAR, -1 the FE penalty (contact_fe.hpp)
    InitialPenetration initial = InitialPenetration::None;
    double friction = 0;          // FRIC_COEF
    int friction_function = -1;   // FRIC_FUNC: coefficient against sliding speed; -1 none
    double damp_coef = 0;         // DAMP_COEF (N s/m), added to the characteristic's (FE: per node)
    parser::SourceLoc loc;
};

struct ContactOutput {            // OUTPUT_CONTACT
    std::string name;
    int contact = -1;
    std::string filter;
    parser::SourceLoc loc;
};

struct Model {
    std::string deck_path;
    std::string deck_sha256;
    std::string run_id;
    Control control;
    std::vector<FunctionXY> functions;
    std::vector<System> systems;
    std::vector<Body> bodies;
    std::vector<Joint> joints;   // joints[j].child is unique: a body has one parent joint
    std::vector<Motion> motions;
    std::vector<SystemAcceleration> accelerations;
    std::vector<BodyOutput> body_outputs;
    std::vector<JointDofOutput> joint_outputs;
    std::vector<JointConstraintOutput> constraint_outputs;
    std::vector<Characteristic> characteristics;
    std::vector<Restraint> restraints;
    std::vector<RestraintOutput> restraint_outputs;
    std::vector<PointLoad> point_loads;
    std::vector<BodyRelOutput> body_rel_outputs;
    std::vector<InjurySpec> injuries;
    fe::FeModel fe;                      // every FE_MODEL of the deck (solver/fe/fe_model.hpp)
    std::vector<FeOutput> fe_outputs;
    std::vector<Surface> surfaces;
    std::vector<Contact> contacts;
    std::vector<FeSurface> fe_surfaces;
    std::vector<ContactOutput> contact_outputs;
    std::vector<std::string> warnings;   // complete messages with file:line
    std::vector<std::string> deck_files; // for runtime messages: loc.file indexes this

    std::string where(parser::SourceLoc loc) const;
    double total_mass() const;
};

// The FE models that CONTACT.FE_FE contacts join, which must share one step (each group sorted,
// the groups by their first model; a model in no FE_FE contact is a group of its own).
std::vector<std::vector<int>> fe_step_groups(const Model& model);

}  // namespace occ::solver
