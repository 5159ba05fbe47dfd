#include "solver/model/compile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "parser/reader.hpp"
#include "parser/text_util.hpp"
#include "solver/model/compile_fe.hpp"

namespace occ::solver {

using parser::DeckIndex;
using parser::Record;

namespace {

// Keywords handled here or by the parser itself (structure, comments).
const std::vector<std::string> kCompiled = {
    "MADYMO", "MADYMO_INCLUDE", "INCLUDE", "DEFINE", "GROUP_DEFINE", "COMMENT", "DISABLE", "TABLE", "RUNID",
    "CONTROL_ALLOCATION", "TYPEDEFS", "FUNCTION.XY", "CONTROL_ANALYSIS.TIME", "CONTROL_OUTPUT", "LOAD.SYSTEM_ACC",
    "SYSTEM.REF_SPACE", "SYSTEM.MODEL", "BODY.RIGID", "JOINT.FREE", "JOINT.BRAC", "JOINT.SPHE", "JOINT.REVO",
    "JOINT.TRAN", "JOINT.CYLI", "JOINT.UNIV", "JOINT.PLAN", "CRDSYS_OBJECT_1.MB", "CRDSYS_OBJECT_2.MB",
    "ORIENTATION.SUCCESSIVE_ROT", "ORIENTATION.MATRIX", "ORIENTATION.VECTOR", "CRDSYS_OBJECT.MB", "POINT_OBJECT.MB",
    "POINT_OBJECT_1.MB", "POINT_OBJECT_2.MB", "INITIAL.JOINT_POS", "INITIAL.JOINT_VEL", "INITIAL.JOINT_STATUS",
    "MOTION.JOINT_POS", "MOTION.JOINT_VEL", "MOTION.JOINT_ACC", "OUTPUT_BODY", "OUTPUT_JOINT_DOF",
    "OUTPUT_JOINT_CONSTRAINT", "INJURY.TTI", "INJURY.HIC", "INJURY.PEAK", "INJURY.VC", "CHARACTERISTIC.LOAD",
    "RESTRAINT.JOINT", "RESTRAINT.KELVIN", "RESTRAINT.SIX_DOF", "COMP_SIX_DOF", "OUTPUT_RESTRAINT",
    "RESTRAINT.JOINT_STOP", "RESTRAINT.CARDAN", "RESTRAINT.POINT", "LOAD.POINT", "OUTPUT_BODY_REL",
    "CHARACTERISTIC.CONTACT", "SURFACE.ELLIPSOID", "SURFACE.PLANE", "SURFACE.CYLINDER", "GROUP_MB", "CONTACT.MB_MB", "CONTACT_FORCE.CHAR",
    "OUTPUT_CONTACT", "CONTACT.MB_FE", "CONTACT.FE_FE"};

Mat3 axis_rotation(const std::string& axis, double angle) {
    Vec3 a = axis == "X" ? Vec3::UnitX() : axis == "Y" ? Vec3::UnitY() : Vec3::UnitZ();
    return Eigen::AngleAxisd(angle, a).toRotationMatrix();
}

class Compiler {
public:
    explicit Compiler(const DeckIndex& ix) : ix_(ix) {}

    Model run() {
        const parser::Deck& deck = ix_.deck();
        for (const auto& f : deck.files) m_.deck_files.push_back(f.path);
        m_.deck_path = deck.files.empty() ? "" : deck.files[0].path;
        for (const auto& w : ix_.warnings()) m_.warnings.push_back(w.message);
        refuse_planned();
        const Record& root = deck.root;
        if (const Record* r = ix_.child(root, "RUNID")) m_.run_id = parser::trim(r->text);
        for (const auto& e : ix_.entries())
            if (e.record->keyword == "FUNCTION.XY") function(*e.record);
        control(root);
        for (const Record* s : ix_.children(root, "SYSTEM.MODEL")) system(*s);
        for (const Record* s : ix_.children(root, "SYSTEM.MODEL")) joints_of(*s);
        {
            // A system's own, then the root's (a load case fixes or positions an included
            // dummy's joint without editing the dummy: JOINT="/DoTSID/Pelvis_jnt").
            std::set<std::pair<int, int>> prescribed;
            std::vector<std::pair<const Record*, int>> motions;
            for (const Record* s : ix_.children(root, "SYSTEM.MODEL")) initial_and_motions(*s, prescribed, motions);
            initial_and_motions(root, prescribed, motions);
            for (const auto& [r, ji] : motions)
                if (m_.joints[ji].locked)
                    ix_.fail(*r, "JOINT", "the joint is locked by INITIAL.JOINT_STATUS STATUS=\"LOCK\"; a locked joint cannot "
                                          "also be prescribed by a MOTION (remove one of them)");
        }
        for (const auto& e : ix_.entries())
            if (e.record->keyword == "CHARACTERISTIC.LOAD" || e.record->keyword == "CHARACTERISTIC.CONTACT")
                characteristic(*e.record);
        for (const auto& e : ix_.entries())
            if (e.record->keyword.rfind("RESTRAINT.", 0) == 0) restraint(*e.record);
        for (const Record* a : ix_.children(root, "LOAD.SYSTEM_ACC")) acceleration(*a);
        for (const auto& e : ix_.entries())
            if (e.record->keyword == "LOAD.POINT") point_load(*e.record);
        for (const Record* o : ix_.children(root, "OUTPUT_BODY")) body_output(*o);
        for (const Record* o : ix_.children(root, "OUTPUT_BODY_REL")) body_rel_output(*o);
        for (const Record* o : ix_.children(root, "OUTPUT_JOINT_DOF")) joint_output(*o);
        for (const Record* o : ix_.children(root, "OUTPUT_JOINT_CONSTRAINT")) constraint_output(*o);
        for (const Record* o : ix_.children(root, "OUTPUT_RESTRAINT")) restraint_output(*o);
        for (const Record* r : ix_.children(root))
            if (r->keyword.rfind("INJURY.", 0) == 0) injury(*r);
        fe_groups_ = compile_fe(ix_, m_, FeCompileMaps{function_index_, body_index_, system_index_,
                                                        [this](const Record& c) { return frame_of(c); }});
        for (const auto& e : ix_.entries())
            if (e.record->keyword.rfind("SURFACE.", 0) == 0) surface(*e.record);
        for (const Record* c : ix_.children(root))
            if (c->keyword.rfind("CONTACT.", 0) == 0) contact(*c);
        for (const Record* o : ix_.children(root, "OUTPUT_CONTACT")) contact_output(*o);
        return std::move(m_);
    }

private:
    void refuse_planned() {
        for (const auto& e : ix_.entries()) {
            if (!e.spec || e.spec->implemented) continue;
            ix_.fail(*e.record, "", e.record->keyword + " is not implemented yet (it comes with " + e.spec->planned +
                                        "); remove it or wrap it in <DISABLE> to run the rest of the deck");
        }
    }

    void control(const Record& root) {
        const Record* c = ix_.child(root, "CONTROL_ANALYSIS.TIME");
        if (!c)
            throw parser::DeckError(ix_.deck().where(root) +
                                        ": MADYMO: the deck has no CONTROL_ANALYSIS.TIME (TIME_END and TIME_STEP are needed to run)",
                                    root.loc);
        Control& k = m_.control;
        k.time_start = ix_.real(*c, "TIME_START");
        k.time_end = ix_.real(*c, "TIME_END");
        k.time_step = ix_.real(*c, "TIME_STEP");
        k.method = ix_.str(*c, "INT_MTH") == "RUNGE_KUTTA" ? IntegrationMethod::RungeKutta4 : IntegrationMethod::Euler;
        if (k.time_end <= k.time_start)
            ix_.fail(*c, "TIME_END", "must be later than TIME_START (" + fmt(k.time_start) + " s)");
        if (k.time_step > k.time_end - k.time_start)
            ix_.fail(*c, "TIME_STEP", "is longer than the simulated interval TIME_END - TIME_START");
        // Default output interval: 0.1 ms (10 kHz, the usual crash-test sampling), never finer than the step.
        k.output_step = std::max(k.time_step, 1e-4);
        k.output_step_ani = k.output_step;
        if (const Record* o = ix_.child(root, "CONTROL_OUTPUT")) {
            k.output_step = ix_.real(*o, "TIME_STEP");
            k.output_step_ani = o->find("TIME_STEP_ANI") ? ix_.real(*o, "TIME_STEP_ANI") : k.output_step;
            if (k.output_step < k.time_step * (1 - 1e-12))
                ix_.fail(*o, "TIME_STEP", "output interval is shorter than the analysis time step (CONTROL_ANALYSIS.TIME TIME_STEP=" +
                                              fmt(k.time_step) + " s)");
            if (k.output_step_ani < k.time_step * (1 - 1e-12))
                ix_.fail(*o, "TIME_STEP_ANI", "output interval is shorter than the analysis time step (CONTROL_ANALYSIS.TIME TIME_STEP=" +
                                                  fmt(k.time_step) + " s)");
        }
    }

    void function(const Record& r) {
        FunctionXY f;
        f.name = ix_.path_of(r);
        const Record* t = ix_.child(r, "TABLE");
        if (!t) ix_.fail(r, "", "needs a <TABLE TYPE=\"XY_PAIR\"> child with | XI YI | rows");
        const parser::Table& tab = ix_.table(*t);
        if (tab.rows.empty()) ix_.fail(*t, "", "the table has no rows");
        double xs = ix_.real(r, "X_SCALE"), ys = ix_.real(r, "Y_SCALE");
        std::string mod = ix_.str(r, "FUNC_MOD");
        for (size_t i = 0; i < tab.rows.size(); ++i) {
            double x = tab.rows[i][0] * xs, y = tab.rows[i][1] * ys;
            if (mod == "ABS") y = std::abs(y);
            if (mod == "NEGATE") y = -y;
            if (!f.x.empty() && !(x > f.x.back()))
                throw parser::DeckError(ix_.deck().where(parser::SourceLoc{t->loc.file, tab.row_lines[i]}) +
                                            ": FUNCTION.XY \"" + r.name() + "\": XI must increase strictly: row " +
                                            std::to_string(i + 1) + " has XI=" + fmt(tab.rows[i][0]) + " after " +
                                            fmt(tab.rows[i - 1][0]),
                                        {t->loc.file, tab.row_lines[i]});
            f.x.push_back(x);
            f.y.push_back(y);
        }
        function_index_[&r] = static_cast<int>(m_.functions.size());
        m_.functions.push_back(std::move(f));
    }

    int function_ref(const Record& r, const char* attr) {
        const Record* f = ix_.ref(r, attr);
        if (!f) return -1;
        return function_index_.at(f);
    }

    Mat3 orientation(const Record* o) {
        if (!o) return Mat3::Identity();
        if (o->keyword == "ORIENTATION.SUCCESSIVE_ROT")
            return axis_rotation(ix_.str(*o, "AXIS_1"), ix_.real(*o, "R1")) *
                   axis_rotation(ix_.str(*o, "AXIS_2"), ix_.real(*o, "R2")) *
                   axis_rotation(ix_.str(*o, "AXIS_3"), ix_.real(*o, "R3"));
        if (o->keyword == "ORIENTATION.VECTOR") {
            auto a = ix_.vec3(*o, "AXIS");
            Vec3 axis(a[0], a[1], a[2]);
            if (axis.norm() == 0) ix_.fail(*o, "AXIS", "the rotation axis must not be zero");
            return Eigen::AngleAxisd(ix_.real(*o, "ANGLE"), axis.normalized()).toRotationMatrix();
        }
        auto v = ix_.vec(*o, "MATRIX");
        if (v.size() != 9) ix_.fail(*o, "MATRIX", "expected 9 values (row by row), got " + std::to_string(v.size()));
        Mat3 m;
        m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
        if ((m * m.transpose() - Mat3::Identity()).norm() > 1e-6 || m.determinant() < 0)
            ix_.fail(*o, "MATRIX", "not a rotation: the matrix must be orthonormal with determinant +1");
        return m;
    }

    void system(const Record& s) {
        System sys;
        sys.name = "/" + s.name();
        int si = static_cast<int>(m_.systems.size());
        for (const Record* b : ix_.children(s, "BODY.RIGID")) {
            Body body;
            body.name = ix_.path_of(*b);
            body.system = si;
            body.loc = b->loc;
            body.mass = ix_.real(*b, "MASS");
            // Every body has a parent joint; a massless body makes its joint's equations singular.
            if (body.mass <= 0)
                ix_.fail(*b, "MASS", "must be positive: a body on a joint needs mass (and inertia) to move; "
                                     "massless geometry belongs on a body that has mass");
            auto c = ix_.vec3(*b, "CENTRE_OF_GRAVITY");
            body.com = Vec3(c[0], c[1], c[2]);
            auto in = ix_.vec(*b, "INERTIA");
            // INERTIA = Ixx Iyy Izz Ixy Iyz Ixz: the entries of the symmetric tensor.
            Mat3 I;
            I << in[0], in[3], in[5], in[3], in[1], in[4], in[5], in[4], in[2];
            Mat3 R = orientation(ix_.ref(*b, "ORIENT_INERTIA"));
            body.inertia = R * I * R.transpose();
            check_inertia(*b, body);
            body.compensate = ix_.str(*b, "COMPENSATE") == "ON";   // resolved with the FE supports (compile_fe)
            body.own = MassProperties{body.mass, body.com, body.inertia};
            body_index_[b] = static_cast<int>(m_.bodies.size());
            sys.bodies.push_back(static_cast<int>(m_.bodies.size()));
            m_.bodies.push_back(std::move(body));
        }
        system_index_[&s] = si;
        m_.systems.push_back(std::move(sys));
    }

    void check_inertia(const Record& r, const Body& b) {
        Eigen::SelfAdjointEigenSolver<Mat3> es(b.inertia);
        Vec3 p = es.eigenvalues();
        double scale = std::max(1e-300, p.cwiseAbs().maxCoeff());
        if (b.mass == 0 && scale <= 1e-300) return;  // a massless body carries no inertia
        if (p.minCoeff() <= 1e-12 * scale)
            ix_.fail(r, "INERTIA", "not physical: the inertia tensor must be positive definite (principal moments " +
                                       fmt(p[0]) + " " + fmt(p[1]) + " " + fmt(p[2]) + " kg*m^2)");
        // Principal moments of a real body satisfy the triangle inequality I1 + I2 >= I3.
        if (p[0] + p[1] < p[2] * (1 - 1e-9))
            ix_.fail(r, "INERTIA", "not physical: principal moments " + fmt(p[0]) + " + " + fmt(p[1]) + " < " + fmt(p[2]) +
                                       " violate the triangle inequality (no mass distribution has them)");
    }

    static std::string fmt(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v);
        return buf;
    }

    Frame frame_of(const Record& crdsys) {
        Frame f;
        auto p = ix_.vec3(crdsys, "POS");
        f.origin = Vec3(p[0], p[1], p[2]);
        f.rot = orientation(ix_.ref(crdsys, "ORIENT"));
        return f;
    }

    int body_ref(const Record& r, const char* attr) {
        const Record* b = ix_.ref(r, attr);
        return b ? body_index_.at(b) : -1;
    }

    void joints_of(const Record& s) {
        int si = system_index_.at(&s);
        std::unordered_map<int, const Record*> parent_joint_of;   // child body -> its joint
        std::vector<int> joint_ids;
        for (const Record* j : ix_.children(s)) {
            if (j->keyword.rfind("JOINT.", 0) != 0) continue;
            Joint jt;
            jt.name = ix_.path_of(*j);
            jt.system = si;
            jt.loc = j->loc;
            static const std::map<std::string, JointType> types = {
                {"JOINT.FREE", JointType::Free}, {"JOINT.BRAC", JointType::Brac}, {"JOINT.SPHE", JointType::Sphe},
                {"JOINT.REVO", JointType::Revo}, {"JOINT.TRAN", JointType::Tran}, {"JOINT.CYLI", JointType::Cyli},
                {"JOINT.UNIV", JointType::Univ}, {"JOINT.PLAN", JointType::Plan}};
            jt.type = types.at(j->keyword);
            const Record* c1 = ix_.child(*j, "CRDSYS_OBJECT_1.MB");
            const Record* c2 = ix_.child(*j, "CRDSYS_OBJECT_2.MB");
            if (!c2) ix_.fail(*j, "", "needs a CRDSYS_OBJECT_2.MB child naming the child body (BODY=...)");
            jt.child = body_ref(*c2, "BODY");
            jt.child_frame = frame_of(*c2);
            if (c1) {
                jt.parent = body_ref(*c1, "BODY");
                jt.parent_frame = frame_of(*c1);
            }
            if (m_.bodies[jt.child].system != si)
                ix_.fail(*c2, "BODY", "the child body belongs to another system; a joint connects bodies of its own system");
            if (jt.parent >= 0 && m_.bodies[jt.parent].system != si)
                ix_.fail(*c1, "BODY", "the parent body belongs to another system; a joint connects bodies of its own system");
            if (jt.parent == jt.child)
                ix_.fail(*c2, "BODY", "the joint's parent and child are the same body");
            auto [it, fresh] = parent_joint_of.emplace(jt.child, j);
            if (!fresh)
                ix_.fail(*c2, "BODY", "body \"" + m_.bodies[jt.child].name + "\" is already the child of " +
                                          it->second->keyword + " \"" + it->second->name() + "\" (" +
                                          ix_.deck().where(*it->second) + "); a body has one parent joint");
            joint_index_[j] = static_cast<int>(m_.joints.size());
            joint_ids.push_back(static_cast<int>(m_.joints.size()));
            m_.joints.push_back(std::move(jt));
        }
        System& sys = m_.systems[si];
        for (int b : sys.bodies)
            if (!parent_joint_of.count(b))
                throw parser::DeckError(m_.where(m_.bodies[b].loc) + ": BODY.RIGID \"" + leaf(m_.bodies[b].name) +
                                            "\": the body has no joint; connect it with a JOINT (JOINT.FREE for a body that moves freely)",
                                        m_.bodies[b].loc);
        // Tree order: a joint after the joint of its parent body; what never reaches the
        // reference space is a closed loop.
        std::vector<int> order;
        std::set<int> placed_bodies;
        std::vector<int> pending = joint_ids;
        while (!pending.empty()) {
            size_t before = pending.size();
            for (auto it = pending.begin(); it != pending.end();) {
                const Joint& jt = m_.joints[*it];
                if (jt.parent < 0 || placed_bodies.count(jt.parent)) {
                    order.push_back(*it);
                    placed_bodies.insert(jt.child);
                    it = pending.erase(it);
                } else ++it;
            }
            if (pending.size() == before) {
                const Joint& jt = m_.joints[pending.front()];
                throw parser::DeckError(m_.where(jt.loc) + ": " + joint_type_keyword(jt.type) + " \"" + leaf(jt.name) +
                                            "\": the joints form a closed loop (no path to the reference space); "
                                            "closed chains are not supported: open the loop with a restraint",
                                        jt.loc);
            }
        }
        sys.joints = order;
        std::vector<int> body_order;
        for (int j : order) body_order.push_back(m_.joints[j].child);
        sys.bodies = body_order;
    }

    static std::string leaf(const std::string& path) { return path.substr(path.rfind('/') + 1); }

    int dof_index(const std::string& d) {
        static const char* names[] = {"D1", "D2", "D3", "R1", "R2", "R3"};
        for (int i = 0; i < 6; ++i)
            if (d == names[i]) return i;
        return -1;
    }

    std::string dof_list(JointType t) {
        std::string s;
        for (Dof d : joint_dofs(t)) s += (s.empty() ? "" : " ") + std::string(dof_name(d));
        return s.empty() ? "none" : s;
    }

    bool has_dof(JointType t, int d) {
        const auto& v = joint_dofs(t);
        return std::find(v.begin(), v.end(), static_cast<Dof>(d)) != v.end();
    }

    // motions: record, joint (the lock may come later, in the root's records)
    void initial_and_motions(const Record& s, std::set<std::pair<int, int>>& prescribed,
                             std::vector<std::pair<const Record*, int>>& motions) {
        for (const Record* r : ix_.children(s)) {
            const std::string& k = r->keyword;
            if (k != "INITIAL.JOINT_POS" && k != "INITIAL.JOINT_VEL" && k != "INITIAL.JOINT_STATUS" &&
                k.rfind("MOTION.", 0) != 0)
                continue;
            int ji = joint_index_.at(ix_.ref(*r, "JOINT"));
            Joint& jt = m_.joints[ji];
            std::string type_kw = joint_type_keyword(jt.type);
            if (k == "INITIAL.JOINT_POS") {
                for (int d = 0; d < 6; ++d) {
                    const char* name = dof_name(d);
                    if (!r->find(name)) continue;
                    if (!has_dof(jt.type, d))
                        ix_.fail(*r, name, type_kw + " \"" + leaf(jt.name) + "\" has coordinates " + dof_list(jt.type) +
                                               "; " + name + " is not one of them");
                    jt.q0[d] = ix_.real(*r, name);
                }
            } else if (k == "INITIAL.JOINT_VEL") {
                initial_velocity(*r, jt);
            } else if (k == "INITIAL.JOINT_STATUS") {
                jt.locked = ix_.str(*r, "STATUS") == "LOCK";
                lock_record_[ji] = jt.locked ? r : nullptr;
                lock_by_load_case_[ji] = jt.locked && &s == &ix_.deck().root;
                if (jt.locked && &s != &ix_.deck().root) locked_in_system_[ji] = true;
            } else {
                Motion mo;
                mo.joint = ji;
                mo.loc = r->loc;
                mo.kind = k == "MOTION.JOINT_POS" ? MotionKind::Position
                          : k == "MOTION.JOINT_VEL" ? MotionKind::Velocity : MotionKind::Acceleration;
                mo.dof = dof_index(ix_.str(*r, "DOF"));
                mo.function = function_ref(*r, "FUNC");
                if (!has_dof(jt.type, mo.dof))
                    ix_.fail(*r, "DOF", type_kw + " \"" + leaf(jt.name) + "\" has coordinates " + dof_list(jt.type) +
                                            "; " + dof_name(mo.dof) + " is not one of them");
                if (!prescribed.insert({ji, mo.dof}).second)
                    ix_.fail(*r, "DOF", "this coordinate is already prescribed by another MOTION");
                m_.motions.push_back(mo);
                motions.emplace_back(r, ji);
            }
        }
    }

    void initial_velocity(const Record& r, Joint& jt) {
        // V1-V3 linear and V4-V6 angular (parent joint frame); one- and two-coordinate
        // joints list their coordinates' velocities in order (deck-dialect.md).
        const auto& dofs = joint_dofs(jt.type);
        static const char* v[] = {"V1", "V2", "V3", "V4", "V5", "V6"};
        bool by_order = dofs.size() == 1 || dofs.size() == 2;
        for (int i = 0; i < 6; ++i) {
            if (!r.find(v[i])) continue;
            double val = ix_.real(r, v[i]);
            if (by_order) {
                if (i >= static_cast<int>(dofs.size()))
                    ix_.fail(r, v[i], std::string(joint_type_keyword(jt.type)) + " \"" + leaf(jt.name) + "\" has " +
                                          (dofs.size() == 1 ? "one coordinate (" + dof_list(jt.type) + "): only V1 applies"
                                                            : "two coordinates (" + dof_list(jt.type) + "): only V1 and V2 apply"));
                jt.v0[i] = val;   // kept as V1..V6 (model.hpp); the kernel maps them
            } else {
                if (!has_dof(jt.type, i) && val != 0)
                    ix_.fail(r, v[i], std::string(joint_type_keyword(jt.type)) + " has coordinates " + dof_list(jt.type) +
                                          ": it cannot move along " + dof_name(i));
                jt.v0[i] = val;
            }
        }
    }

    void acceleration(const Record& r) {
        SystemAcceleration a;
        a.function = {function_ref(r, "AX_FUNC"), function_ref(r, "AY_FUNC"), function_ref(r, "AZ_FUNC")};
        for (const Record* s : ix_.refs(r, "SYSTEM_LIST")) {
            if (s->keyword != "SYSTEM.MODEL") continue;   // the reference space does not move
            a.systems.push_back(system_index_.at(s));
        }
        m_.accelerations.push_back(std::move(a));
    }

    void body_output(const Record& r) {
        BodyOutput o;
        o.name = r.name();
        o.loc = r.loc;
        static const std::map<std::string, BodySignal> sig = {
            {"LIN_ACC", BodySignal::LinAcc}, {"LIN_VEL", BodySignal::LinVel}, {"LIN_DISP", BodySignal::LinDisp},
            {"LIN_POS", BodySignal::LinPos}, {"ANG_ACC", BodySignal::AngAcc}, {"ANG_VEL", BodySignal::AngVel},
            {"ANG_POS", BodySignal::AngPos}};
        o.signal = sig.at(ix_.str(r, "SIGNAL_TYPE"));
        o.frame = ix_.str(r, "CRDSYS") == "OBJECT_1" ? OutputFrame::Body : OutputFrame::RefSpace;
        std::string filter = ix_.str(r, "FILTER");
        o.filter = filter == "NONE" ? "" : filter;
        const Record* c = ix_.child(r, "CRDSYS_OBJECT_1.MB");
        if (!c) ix_.fail(r, "", "needs a CRDSYS_OBJECT_1.MB child giving the body and the point (BODY=... POS=...)");
        o.body = body_ref(*c, "BODY");
        if (o.body < 0) ix_.fail(*c, "BODY", "an OUTPUT_BODY needs the body whose point it measures");
        auto p = ix_.vec3(*c, "POS");
        o.point = Vec3(p[0], p[1], p[2]);
        check_output_name(r, o.name);
        m_.body_outputs.push_back(std::move(o));
    }

    void joint_output(const Record& r) {
        JointDofOutput o;
        o.name = r.name();
        o.loc = r.loc;
        o.joint = joint_index_.at(ix_.ref(r, "JOINT"));
        std::string s = ix_.str(r, "SIGNAL_TYPE");
        o.signal = s == "VEL" ? JointSignal::Velocity : s == "ACC" ? JointSignal::Acceleration : JointSignal::Position;
        check_output_name(r, o.name);
        m_.joint_outputs.push_back(std::move(o));
    }

    void constraint_output(const Record& r) {
        JointConstraintOutput o;
        o.name = r.name();
        o.loc = r.loc;
        o.joint = joint_index_.at(ix_.ref(r, "JOINT"));
        o.torque = ix_.str(r, "SIGNAL_TYPE") == "TORQUE";
        o.on_child = ix_.str(r, "SELECT_OBJECT") == "CHILD";
        std::string filter = ix_.str(r, "FILTER");
        o.filter = filter == "NONE" ? "" : filter;
        check_output_name(r, o.name);
        m_.constraint_outputs.push_back(std::move(o));
    }

    // The output an injury criterion reads, checked for the signal the criterion needs.
    // rel_ok: an OUTPUT_BODY_REL does as well (a deflection relative to another body).
    std::string injury_output(const Record& r, const char* attr, const char* signal, bool rel_ok = false) {
        const Record* o = ix_.ref(r, attr);
        bool body = o->keyword == "OUTPUT_BODY" || (rel_ok && o->keyword == "OUTPUT_BODY_REL");
        bool cell = o->keyword == "OUTPUT_JOINT_CONSTRAINT";
        if (signal && (!body || ix_.str(*o, "SIGNAL_TYPE") != signal)) {
            const std::string has = o->keyword.rfind("OUTPUT_BODY", 0) == 0
                                        ? " with SIGNAL_TYPE=\"" + ix_.str(*o, "SIGNAL_TYPE") + "\""
                                        : std::string();
            ix_.fail(r, attr, std::string("needs an OUTPUT_BODY") + (rel_ok ? " or OUTPUT_BODY_REL" : "") +
                                  " with SIGNAL_TYPE=\"" + signal + "\" (" + ix_.deck().where(*o) + " is " + o->keyword + has +
                                  ")");
        }
        if (!signal && !body && !cell)
            ix_.fail(r, attr, "needs an OUTPUT_BODY or OUTPUT_JOINT_CONSTRAINT (components X Y Z RES)");
        return o->name();
    }

    void injury(const Record& r) {
        InjurySpec s;
        s.name = r.name();
        s.loc = r.loc;
        const std::string& k = r.keyword;
        if (k == "INJURY.TTI") {
            s.kind = InjuryKind::Tti;
            for (const char* a : {"UPPER_RIB", "LOWER_RIB", "T12"}) s.outputs.push_back(injury_output(r, a, "LIN_ACC"));
            s.component = ix_.str(r, "COMPONENT");
        } else if (k == "INJURY.HIC") {
            s.kind = InjuryKind::Hic;
            s.outputs.push_back(injury_output(r, "OUTPUT_ACC", "LIN_ACC"));
            s.window = ix_.real(r, "TIME_WINDOW");
            if (s.window > 0.036 + 1e-12)
                ix_.fail(r, "TIME_WINDOW", "HIC windows are at most 0.036 s (HIC36); 0.015 s is HIC15");
        } else if (k == "INJURY.PEAK") {
            s.kind = InjuryKind::Peak;
            s.outputs.push_back(injury_output(r, "OUTPUT", nullptr));
            s.component = ix_.str(r, "COMPONENT");
        } else {
            s.kind = InjuryKind::Vc;
            s.outputs.push_back(injury_output(r, "OUTPUT_DISP", "LIN_DISP", true));
            s.component = ix_.str(r, "COMPONENT");
            s.chest_depth = ix_.real(r, "CHEST_DEPTH");
            s.scale = ix_.real(r, "SCALE");
        }
        for (const auto& other : m_.injuries)
            if (other.name == s.name) ix_.fail(r, "NAME", "another INJURY is already called \"" + s.name + "\"");
        m_.injuries.push_back(std::move(s));
    }

    // ---- characteristics and restraints (docs/theory-restraints.md) ----

    void warn(const Record& r, std::string_view attr, const std::string& what) {
        m_.warnings.push_back(parser::error_prefix(ix_.deck(), r, attr) + what);
    }

    static FunctionXY reflected(const FunctionXY& f) {
        FunctionXY g;
        g.name = f.name;
        const size_t n = f.x.size();
        for (size_t i = 0; i < n; ++i) {
            g.x.push_back(-f.x[n - 1 - i]);
            g.y.push_back(-f.y[n - 1 - i]);
        }
        return g;
    }

    // "row 3 (file:line) XI=.. YI=.." of a FUNCTION.XY, for messages about its shape.
    std::string function_row(const Record& fn, size_t i) {
        const FunctionXY& f = m_.functions[static_cast<size_t>(function_index_.at(&fn))];
        std::string at;
        if (const Record* t = ix_.child(fn, "TABLE")) {
            const parser::Table& tab = ix_.table(*t);
            if (i < tab.row_lines.size()) at = " (" + ix_.deck().where(parser::SourceLoc{t->loc.file, tab.row_lines[i]}) + ")";
        }
        return "row " + std::to_string(i + 1) + at + " XI=" + fmt(f.x[i]) + " YI=" + fmt(f.y[i]);
    }

    // Index of the first row where f decreases (strict: where it does not increase), or -1.
    static int first_descent(const FunctionXY& f, bool strict) {
        for (size_t i = 1; i < f.y.size(); ++i)
            if (strict ? !(f.y[i] > f.y[i - 1]) : f.y[i] < f.y[i - 1]) return static_cast<int>(i);
        return -1;
    }

    void characteristic(const Record& r) {
        Characteristic c;
        c.name = ix_.path_of(r);
        c.loc = r.loc;
        c.contact = r.keyword == "CHARACTERISTIC.CONTACT";
        c.stress = c.contact && ix_.str(r, "CONTACT_MODEL") == "STRESS";
        if (c.contact) contact_characteristic_checks(r);
        const Record* lf = ix_.ref(r, "LOAD_FUNC");
        const Record* uf = ix_.ref(r, "UNLOAD_FUNC");
        const FunctionXY& L = m_.functions[static_cast<size_t>(function_index_.at(lf))];
        const std::string hm = ix_.str(r, "HYS_MODEL");
        c.hysteresis = hm == "1" ? Hysteresis::Shifted : hm == "2" ? Hysteresis::Slope : Hysteresis::None;
        c.elastic_limit = ix_.real(r, "ELAS_LIMIT");
        c.damp_coef = ix_.real(r, "DAMP_COEF");
        c.damp_function = function_ref(r, "DAMP_VEL_FUNC");
        const bool has_slope = r.find("HYS_SLOPE") != nullptr;
        if (c.hysteresis == Hysteresis::None) {
            if (uf) warn(r, "UNLOAD_FUNC", "is not used: HYS_MODEL is NONE (elastic: unloading follows LOAD_FUNC)");
            if (has_slope) warn(r, "HYS_SLOPE", "is not used: HYS_MODEL is NONE");
            if (r.find("ELAS_LIMIT")) warn(r, "ELAS_LIMIT", "is not used: HYS_MODEL is NONE (the characteristic is elastic everywhere)");
        } else {
            const std::string model_text = std::string("HYS_MODEL=\"") + hm + "\"";
            if (c.hysteresis == Hysteresis::Shifted && !uf)
                ix_.fail(r, "HYS_MODEL", "unloading follows UNLOAD_FUNC shifted to the point of maximum deflection: give "
                                         "UNLOAD_FUNC (a FUNCTION.XY of the deflection)");
            if (c.hysteresis == Hysteresis::Slope && !has_slope)
                ix_.fail(r, "HYS_MODEL", "unloading starts with the stiffness HYS_SLOPE: give HYS_SLOPE (N/m, or N*m/rad "
                                         "for a rotation)");
            if (c.hysteresis == Hysteresis::Shifted && has_slope)
                warn(r, "HYS_SLOPE", "is not used by HYS_MODEL=\"1\" (it unloads along the shifted UNLOAD_FUNC)");
            int i = first_descent(L, false);
            if (i >= 0)
                ix_.fail(r, "LOAD_FUNC", model_text + " needs a non-decreasing loading function: FUNCTION.XY \"" + lf->name() +
                                             "\" decreases from " + function_row(*lf, static_cast<size_t>(i - 1)) + " to " +
                                             function_row(*lf, static_cast<size_t>(i)));
            const double scale = std::max(1.0, *std::max_element(L.y.begin(), L.y.end()) - *std::min_element(L.y.begin(), L.y.end()));
            if (std::abs(L(0.0)) > 1e-12 * scale)
                ix_.fail(r, "LOAD_FUNC", model_text + " needs a loading function through the origin (zero load at zero "
                                             "deflection, so that each unloading branch ends at zero load): FUNCTION.XY \"" +
                                             lf->name() + "\" gives " + fmt(L(0.0)) + " at 0");
            if (c.hysteresis == Hysteresis::Slope) {
                c.hys_slope = ix_.real(r, "HYS_SLOPE");
                if (!(c.hys_slope > 0)) ix_.fail(r, "HYS_SLOPE", "the unloading stiffness must be positive");
                double steepest = 0;
                for (size_t k = 1; k < L.x.size(); ++k)
                    steepest = std::max(steepest, (L.y[k] - L.y[k - 1]) / (L.x[k] - L.x[k - 1]));
                if (c.hys_slope < steepest)
                    warn(r, "HYS_SLOPE", "is less steep than LOAD_FUNC somewhere (" + fmt(steepest) +
                                             "): the unloading line can rise above the loading function there");
            }
            if (uf) {
                const FunctionXY& U = m_.functions[static_cast<size_t>(function_index_.at(uf))];
                const bool strict = c.hysteresis == Hysteresis::Shifted;
                if (strict && U.x.size() < 2)
                    ix_.fail(r, "UNLOAD_FUNC", model_text + " shifts UNLOAD_FUNC until it meets the loading function: it must "
                                                   "increase strictly (at least two rows)");
                int k = first_descent(U, strict);
                if (k >= 0)
                    ix_.fail(r, "UNLOAD_FUNC", model_text + " needs a" + (strict ? " strictly increasing" : " non-decreasing") +
                                                   " unloading function: FUNCTION.XY \"" + uf->name() + "\" goes from " +
                                                   function_row(*uf, static_cast<size_t>(k - 1)) + " to " +
                                                   function_row(*uf, static_cast<size_t>(k)));
                c.unload = {U, reflected(U)};
                c.has_unload = true;
            }
        }
        c.load = {L, reflected(L)};
        characteristic_index_[&r] = static_cast<int>(m_.characteristics.size());
        m_.characteristics.push_back(std::move(c));
    }

    // The characteristic `attr` names, which must be a `keyword` (-1 when the attribute is absent).
    int characteristic_ref(const Record& r, const char* attr, const char* keyword = "CHARACTERISTIC.LOAD") {
        const Record* c = ix_.ref(r, attr);
        if (!c) return -1;
        if (c->keyword != keyword)
            ix_.fail(r, attr, std::string("needs a ") + keyword + " (" + ix_.deck().where(*c) + " is " + c->keyword + ")");
        return characteristic_index_.at(c);
    }

    // ---- multibody contact (docs/theory-contact.md) ----
    void contact_characteristic_checks(const Record& r) {
        const Record* lf = ix_.ref(r, "LOAD_FUNC");
        const FunctionXY& L = m_.functions[static_cast<size_t>(function_index_.at(lf))];
        // Contact pushes the surfaces apart: a force that falls with deeper penetration would
        // let them sink through each other, and a force at zero penetration would act at a distance.
        int i = -1;   // the first fall at positive penetration (a contact never sees negative)
        for (size_t k = 1; k < L.x.size() && i < 0; ++k)
            if (L.x[k] > 0 && L.y[k] < L.y[k - 1]) i = static_cast<int>(k);
        if (i >= 0)
            ix_.fail(r, "LOAD_FUNC", "a contact force must not fall as the penetration grows: FUNCTION.XY \"" + lf->name() +
                                         "\" decreases from " + function_row(*lf, static_cast<size_t>(i - 1)) + " to " +
                                         function_row(*lf, static_cast<size_t>(i)));
        const double scale = std::max(1.0, *std::max_element(L.y.begin(), L.y.end()) - *std::min_element(L.y.begin(), L.y.end()));
        if (std::abs(L(0.0)) > 1e-12 * scale)
            ix_.fail(r, "LOAD_FUNC", "a contact force must be zero at zero penetration: FUNCTION.XY \"" + lf->name() +
                                         "\" gives " + fmt(L(0.0)) + " at 0");
    }

    int contact_characteristic_ref(const Record& r, const char* attr) {
        return characteristic_ref(r, attr, "CHARACTERISTIC.CONTACT");
    }

    InitialPenetration initial_type(const Record& r) {
        const std::string init = ix_.str(r, "INITIAL_TYPE");
        return init == "IGNORE" ? InitialPenetration::Ignore
               : init == "REMOVE" ? InitialPenetration::Remove : InitialPenetration::None;
    }

    void surface(const Record& r) {
        Surface S;
        S.name = ix_.path_of(r);
        S.loc = r.loc;
        S.characteristic = contact_characteristic_ref(r, "CHAR");
        auto v3 = [&](const char* a) {
            const auto p = ix_.vec3(r, a);
            return Vec3(p[0], p[1], p[2]);
        };
        auto centre = [&] {
            const Record* c = ix_.child(r, "CRDSYS_OBJECT_1.MB");
            if (!c) ix_.fail(r, "", "needs a CRDSYS_OBJECT_1.MB child giving its body and centre (BODY=... POS=...)");
            S.body = body_ref(*c, "BODY");
            S.frame = frame_of(*c);
        };
        if (r.keyword == "SURFACE.CYLINDER") {
            S.kind = SurfaceKind::Cylinder;
            centre();
            S.radius = ix_.real(r, "RADIUS");
            S.half_length = 0.5 * ix_.real(r, "LENGTH");
        } else if (r.keyword == "SURFACE.ELLIPSOID") {
            S.kind = SurfaceKind::Ellipsoid;
            centre();
            S.semi_axis = v3("SEMI_AXIS");
            if (!(S.semi_axis.minCoeff() > 0))
                ix_.fail(r, "SEMI_AXIS", "every semi-axis must be positive (a b c in m)");
            S.degree = static_cast<int>(ix_.integer(r, "DEGREE"));
            if (S.degree < 2)
                ix_.fail(r, "DEGREE", "must be at least 2 (2: an ellipsoid; higher: boxier); degree 1 has edges and corners");
        } else {   // SURFACE.PLANE
            S.kind = SurfaceKind::Plane;
            S.body = body_ref(r, "BODY");
            S.p1 = v3("POINT_1");
            S.e1 = v3("POINT_2") - S.p1;
            S.e2 = v3("POINT_3") - S.p1;
            const double scale = std::max(S.e1.norm(), S.e2.norm());
            if (!(S.e1.cross(S.e2).norm() > 1e-9 * scale * scale))
                ix_.fail(r, "POINT_3", "the three points are on one line: they span no plane (its normal is (P2 - P1) x (P3 - P1))");
        }
        surface_index_[&r] = static_cast<int>(m_.surfaces.size());
        m_.surfaces.push_back(std::move(S));
    }

    // A contact side: one SURFACE.* or a GROUP_MB of them.
    std::vector<int> contact_side(const Record& r, const char* attr) {
        const Record* t = ix_.ref(r, attr);
        std::vector<int> out;
        if (t->keyword == "GROUP_MB") {
            for (const Record* s : ix_.refs(*t, "SURFACE_LIST")) {
                if (s->keyword.rfind("SURFACE.", 0) != 0)
                    ix_.fail(*t, "SURFACE_LIST", "lists " + s->keyword + " \"" + s->name() + "\": a GROUP_MB holds surfaces");
                out.push_back(surface_index_.at(s));
            }
        } else if (t->keyword.rfind("SURFACE.", 0) == 0) {
            out.push_back(surface_index_.at(t));
        } else {
            ix_.fail(r, attr, "needs a multibody surface or a GROUP_MB (" + ix_.deck().where(*t) + " is " + t->keyword +
                                  "; FE surfaces come with CONTACT.MB_FE and CONTACT.FE_FE)");
        }
        return out;
    }

    void contact(const Record& r) {
        Contact C;
        C.name = ix_.path_of(r);
        C.loc = r.loc;
        C.friction = ix_.real(r, "FRIC_COEF");
        C.friction_function = function_ref(r, "FRIC_FUNC");
        if (C.friction_function >= 0 && r.find("FRIC_COEF"))
            ix_.fail(r, "FRIC_FUNC", "give FRIC_COEF (a constant) or FRIC_FUNC (a function of the sliding speed), not both");
        C.damp_coef = ix_.real(r, "DAMP_COEF");
        if (r.keyword == "CONTACT.MB_FE") return contact_mb_fe(r, std::move(C));
        if (r.keyword == "CONTACT.FE_FE") return contact_fe_fe(r, std::move(C));
        const std::vector<int> master = contact_side(r, "MASTER_SURFACE"), slave = contact_side(r, "SLAVE_SURFACE");
        // both sides named as surfaces (not GROUP_MBs): a pair that cannot be built is an error
        const bool named = ix_.ref(r, "MASTER_SURFACE")->keyword != "GROUP_MB" && ix_.ref(r, "SLAVE_SURFACE")->keyword != "GROUP_MB";
        // The characteristic: the contact's own (CONTACT_FORCE.CHAR CHAR), else the master's
        // (CONTACT_TYPE MASTER, the default) or the slave's surface CHAR.
        const ContactForce f = contact_force_char(r);
        const int own = f.own;
        const std::string& type = f.type;
        const Record* cf = f.record;
        if (type == "COMBINED" && own >= 0)
            ix_.fail(*cf, "CHAR", "COMBINED puts the master's and the slave's surface CHAR in series: give CHAR "
                                  "(the contact's own characteristic) or CONTACT_TYPE=\"COMBINED\", not both");
        for (int mi : master)
            for (int si : slave) {
                const Surface& M = m_.surfaces[static_cast<size_t>(mi)];
                const Surface& S = m_.surfaces[static_cast<size_t>(si)];
                // two planes or two cylinders: named as the contact's sides, an error; met inside
                // GROUP_MBs (a model's surfaces against each other), that pair is left out, warned
                const bool planes = M.kind == SurfaceKind::Plane && S.kind == SurfaceKind::Plane;
                const bool cylinders = M.kind == SurfaceKind::Cylinder && S.kind == SurfaceKind::Cylinder;
                const std::string unbuilt = !(planes || cylinders) ? std::string()
                                            : "\"" + M.name + "\" and \"" + S.name + "\" are both " +
                                                  (planes ? "planes: no penetration is defined between two planes (give one side an ellipsoid)"
                                                          : "cylinders: contact between two cylinders is not built (give one of them as a "
                                                            "SURFACE.ELLIPSOID, DEGREE 4 or more for a squarer end)");
                if (!unbuilt.empty() && named) ix_.fail(r, "SLAVE_SURFACE", unbuilt);
                if (mi == si || M.body == S.body) {
                    const std::string why = mi == si ? "\"" + M.name + "\" is on both sides"
                                            : M.body < 0 ? "\"" + M.name + "\" and \"" + S.name + "\" are both fixed in the reference space"
                                                         : "\"" + M.name + "\" and \"" + S.name + "\" are on the same body";
                    warn(r, "SLAVE_SURFACE", why + ": they never move against each other, the pair is left out");
                    continue;
                }
                if (!unbuilt.empty()) {
                    warn(r, "SLAVE_SURFACE", unbuilt + ": the pair is left out");
                    continue;
                }
                // a group on both sides (or overlapping groups) lists a pair twice: once is the contact
                const bool seen = std::any_of(C.pairs.begin(), C.pairs.end(), [&](const ContactPair& q) {
                    return (q.master == mi && q.slave == si) || (q.master == si && q.slave == mi);
                });
                if (seen) continue;
                ContactPair p;
                p.master = mi;
                p.slave = si;
                const Surface& src = type == "SLAVE" ? S : M;
                p.characteristic = own >= 0 ? own : src.characteristic;
                if (type == "COMBINED") {
                    for (const Surface* side : {&M, &S})
                        if (side->characteristic < 0)
                            ix_.fail(*cf, "CONTACT_TYPE", "COMBINED needs both surfaces' CHAR: \"" + side->name + "\" (" +
                                                              m_.where(side->loc) + ") has none");
                    p.characteristic = combined_characteristic(*cf, M.characteristic, S.characteristic);
                }
                if (p.characteristic < 0)
                    ix_.fail(r, cf ? "" : "MASTER_SURFACE",
                             "no contact characteristic for the pair \"" + M.name + "\" - \"" + S.name + "\": give the " +
                                 (type == "SLAVE" ? "slave" : "master") + " surface a CHAR (" + m_.where(src.loc) +
                                 "), or the contact a <CONTACT_FORCE.CHAR CHAR=\"...\"/>");
                const Characteristic& ch = m_.characteristics[static_cast<size_t>(p.characteristic)];
                // STRESS needs the contact area: an ellipsoid's section by a plane is an ellipse of
                // closed-form area (contact.cpp); a boxy body's, or two bodies' overlap, is not built
                const Surface& E = M.kind == SurfaceKind::Plane ? S : M;
                const bool plane_pair = M.kind == SurfaceKind::Plane || S.kind == SurfaceKind::Plane;
                if (ch.stress && !(plane_pair && E.kind == SurfaceKind::Ellipsoid && E.degree == 2)) {
                    const std::string why = !plane_pair ? std::string("two bodies' overlap")
                                            : E.kind == SurfaceKind::Cylinder ? "\"" + E.name + "\" is a cylinder"
                                                                              : "\"" + E.name + "\" has DEGREE " + std::to_string(E.degree);
                    ix_.fail(r, cf ? "" : "MASTER_SURFACE",
                             "CHARACTERISTIC.CONTACT \"" + ch.name + "\" (" + m_.where(ch.loc) + ") is a STRESS: the pair \"" +
                                 M.name + "\" - \"" + S.name + "\" has no contact area built (" + why +
                                 "; an ellipsoid of DEGREE 2 against a plane has one); give the force against penetration "
                                 "(CONTACT_MODEL=\"FORCE\")");
                }
                C.pairs.push_back(p);
            }
        if (C.pairs.empty()) ix_.fail(r, "", "has no pair of surfaces that can touch");
        contact_index_[&r] = static_cast<int>(m_.contacts.size());
        m_.contacts.push_back(std::move(C));
    }

    // A contact's CONTACT_FORCE.CHAR: its own CHAR (-1 none) and CONTACT_TYPE (MASTER without one).
    struct ContactForce {
        const Record* record = nullptr;
        int own = -1;
        std::string type = "MASTER";
    };
    ContactForce contact_force_char(const Record& r) {
        ContactForce f;
        f.record = ix_.child(r, "CONTACT_FORCE.CHAR");
        if (f.record) {
            f.type = ix_.str(*f.record, "CONTACT_TYPE");
            f.own = contact_characteristic_ref(*f.record, "CHAR");
        }
        return f;
    }

    // CONTACT.MB_FE: the nodes of an FE surface (the slave) against multibody surfaces (the
    // master). Per master surface the characteristic is the contact's own CHAR, else
    // (CONTACT_TYPE MASTER) the surface's CHAR, else (none, or CONTACT_TYPE SLAVE: the FE side's
    // own stiffness) the penalty stiffness of the slave's material (-1).
    void contact_mb_fe(const Record& r, Contact C) {
        C.kind = ContactKind::MbFe;
        C.initial = initial_type(r);
        const Record* sl = ix_.ref(r, "SLAVE_SURFACE");
        if (sl->keyword != "GROUP_FE")
            ix_.fail(r, "SLAVE_SURFACE", "needs a GROUP_FE, the FE nodes that touch (" + ix_.deck().where(*sl) + " is " +
                                             sl->keyword + "; the master is the multibody side)");
        if (const Record* ms = ix_.ref(r, "MASTER_SURFACE"); ms->keyword == "GROUP_FE")
            ix_.fail(r, "MASTER_SURFACE", "needs a multibody surface or a GROUP_MB: in CONTACT.MB_FE the FE group is the "
                                          "slave (its nodes against the surface); FE against FE is CONTACT.FE_FE");
        C.fe_slave = fe_surface_index(*sl);
        const FeSurface& S = m_.fe_surfaces[static_cast<size_t>(C.fe_slave)];
        const ContactForce f = contact_force_char(r);
        const int own = f.own;
        const std::string& type = f.type;
        if (type == "COMBINED")
            ix_.fail(*f.record, "CONTACT_TYPE", "COMBINED is built for CONTACT.MB_MB only: give the contact its own CHAR, "
                                                "or CONTACT_TYPE=\"MASTER\" (the surface's CHAR) or \"SLAVE\" (a penalty "
                                                "from the FE step and the nodes' mass)");
        for (int mi : contact_side(r, "MASTER_SURFACE")) {
            const Surface& M = m_.surfaces[static_cast<size_t>(mi)];
            ContactPair p;
            p.master = mi;
            p.characteristic = own >= 0 ? own : type == "MASTER" ? M.characteristic : -1;
            const bool stress = p.characteristic >= 0 && m_.characteristics[static_cast<size_t>(p.characteristic)].stress;
            // a bare node (a NODE_LIST node on no segment) has no area and no element stiffness
            if (p.characteristic < 0 || stress)
                for (size_t i = 0; i < S.nodes.size(); ++i)
                    if (stress ? !(S.area[i] > 0) : !S.deformable[i])
                        ix_.fail(r, "SLAVE_SURFACE",
                                 "node " + std::to_string(m_.fe.node_ids[static_cast<size_t>(S.nodes[i])]) + " of GROUP_FE \"" +
                                     S.name + "\" " + (stress ? "has no contact area (it is on no segment of the group), "
                                                                 "which a STRESS characteristic needs"
                                                               : "has no stiffness of its own for a penalty (it is on no "
                                                                 "segment, or only on rigid or NULL elements)") +
                                     ": give the contact a FORCE characteristic (<CONTACT_FORCE.CHAR CHAR=\"...\"/>)");
            C.pairs.push_back(p);
        }
        contact_index_[&r] = static_cast<int>(m_.contacts.size());
        m_.contacts.push_back(std::move(C));
    }

    // CONTACT.FE_FE: the slave group's nodes against the master group's segments (one group on
    // both sides: self contact). The characteristic is the contact's own CHAR, else the
    // FE penalty (FE groups carry no CHAR of their own).
    void contact_fe_fe(const Record& r, Contact C) {
        C.kind = ContactKind::FeFe;
        C.initial = initial_type(r);
        const Record* side[2] = {ix_.ref(r, "MASTER_SURFACE"), ix_.ref(r, "SLAVE_SURFACE")};
        for (int i = 0; i < 2; ++i)
            if (side[i]->keyword != "GROUP_FE")
                ix_.fail(r, i ? "SLAVE_SURFACE" : "MASTER_SURFACE",
                         "needs a GROUP_FE (" + ix_.deck().where(*side[i]) + " is " + side[i]->keyword +
                             "; a multibody surface against FE nodes is CONTACT.MB_FE)");
        C.fe_master = fe_surface_index(*side[0]);
        C.fe_slave = fe_surface_index(*side[1]);
        C.self = C.fe_master == C.fe_slave;
        C.edge_to_edge = ix_.str(r, "EDGE_TO_EDGE") == "ON";
        FeSurface& M = m_.fe_surfaces[static_cast<size_t>(C.fe_master)];
        const FeSurface& S = m_.fe_surfaces[static_cast<size_t>(C.fe_slave)];
        if (M.segments.empty())
            ix_.fail(r, "MASTER_SURFACE", "GROUP_FE \"" + M.name + "\" has no segments (no shell or membrane and no free "
                                          "solid face all of whose nodes are in it): a master needs a surface");
        if (const int turned = orient_sheets(ix_, m_, *side[0], M); turned > 0)
            warn(r, "MASTER_SURFACE", std::to_string(turned) + " shell segment(s) of GROUP_FE \"" + M.name +
                                          "\" were turned to agree with their neighbours (their node order differs)");
        if (C.edge_to_edge && (S.edges.empty() || M.edges.empty()))
            warn(r, "EDGE_TO_EDGE", "GROUP_FE \"" + (S.edges.empty() ? S.name : M.name) +
                                        "\" has no edges of solid faces (edges of shells are not built): EDGE_TO_EDGE does nothing");
        const ContactForce f = contact_force_char(r);
        if (f.type == "COMBINED")
            ix_.fail(*f.record, "CONTACT_TYPE", "COMBINED is built for CONTACT.MB_MB only: give the contact its own CHAR, "
                                                "or none (a penalty from the FE step and the nodes' mass)");
        C.characteristic = f.own;
        const bool stress = f.own >= 0 && m_.characteristics[static_cast<size_t>(f.own)].stress;
        for (size_t i = 0; i < S.nodes.size(); ++i)
            if (stress ? !(S.area[i] > 0) : (f.own < 0 && !S.deformable[i]))
                ix_.fail(r, "SLAVE_SURFACE",
                         "node " + std::to_string(m_.fe.node_ids[static_cast<size_t>(S.nodes[i])]) + " of GROUP_FE \"" +
                             S.name + "\" " + (stress ? "has no contact area, which a STRESS characteristic needs"
                                                     : "has no stiffness of its own for a penalty (on no segment, or only "
                                                       "on rigid or NULL elements)") +
                             ": give the contact a FORCE characteristic (<CONTACT_FORCE.CHAR CHAR=\"...\"/>)");
        contact_index_[&r] = static_cast<int>(m_.contacts.size());
        m_.contacts.push_back(std::move(C));
    }

    int fe_surface_index(const Record& g) {
        if (auto it = fe_surface_index_.find(&g); it != fe_surface_index_.end()) return it->second;
        const int i = static_cast<int>(m_.fe_surfaces.size());
        m_.fe_surfaces.push_back(fe_surface(ix_, m_, fe_groups_, g));
        fe_surface_index_[&g] = i;
        return i;
    }

    // CONTACT_TYPE=COMBINED: the two surfaces' characteristics in series, both carrying the
    // force F at penetrations d_m(F) + d_s(F) = d. Exact for elastic curves: the combined
    // curve has a row at every force where either has one (and extends linearly as both do).
    int combined_characteristic(const Record& r, int cm, int cs) {
        const auto key = std::make_pair(cm, cs);
        if (auto it = combined_index_.find(key); it != combined_index_.end()) return it->second;
        const Characteristic* side[2] = {&m_.characteristics[static_cast<size_t>(cm)], &m_.characteristics[static_cast<size_t>(cs)]};
        std::vector<double> forces = {0.0};
        for (const Characteristic* c : side) {
            if (c->hysteresis != Hysteresis::None || c->damp_coef != 0 || c->damp_function >= 0)
                ix_.fail(r, "CONTACT_TYPE", "COMBINED is built for elastic characteristics without damping: \"" + c->name +
                                                "\" (" + m_.where(c->loc) + ") has " +
                                                (c->hysteresis != Hysteresis::None
                                                     ? "a HYS_MODEL (give the contact its own CHAR, hysteresis included)"
                                                     : "damping (damp the contact itself with its DAMP_COEF)"));
            const FunctionXY& L = c->load[0];
            if (L.x.size() < 2)
                ix_.fail(r, "CONTACT_TYPE", "COMBINED needs contact forces that rise with the penetration: \"" + c->name +
                                                "\" has a one-row LOAD_FUNC");
            for (size_t i = 0; i < L.x.size(); ++i) {
                if (i > 0 && L.x[i] > 0 && !(L.y[i] > L.y[i - 1]))
                    ix_.fail(r, "CONTACT_TYPE", "COMBINED needs contact forces that rise strictly with the penetration (each "
                                                "surface's share of it follows from the force): \"" + c->name + "\" is flat or falls "
                                                "at penetration " + fmt(L.x[i]));
                if (L.x[i] >= 0) forces.push_back(L.y[i]);
            }
        }
        std::sort(forces.begin(), forces.end());
        forces.erase(std::unique(forces.begin(), forces.end()), forces.end());
        // d(F) of one side: its loading function inverted on d >= 0, the end segments extended
        auto share = [](const FunctionXY& L, double F) {
            size_t i = 1;
            while (i + 1 < L.x.size() && (L.x[i] <= 0 || L.y[i] < F)) ++i;
            return L.x[i - 1] + (F - L.y[i - 1]) * (L.x[i] - L.x[i - 1]) / (L.y[i] - L.y[i - 1]);
        };
        FunctionXY f;
        f.name = side[0]->name + " + " + side[1]->name + " (COMBINED)";
        for (double F : forces) {
            if (F < 0) continue;
            f.x.push_back(share(side[0]->load[0], F) + share(side[1]->load[0], F));
            f.y.push_back(F);
        }
        Characteristic c;
        c.name = f.name;
        c.contact = true;
        c.loc = r.loc;
        c.load = {f, reflected(f)};
        const int index = static_cast<int>(m_.characteristics.size());
        m_.characteristics.push_back(std::move(c));
        combined_index_[key] = index;
        return index;
    }

    void contact_output(const Record& r) {
        ContactOutput o;
        o.name = r.name();
        o.loc = r.loc;
        const Record* c = ix_.ref(r, "CONTACT");
        if (c->keyword.rfind("CONTACT.", 0) != 0)
            ix_.fail(r, "CONTACT", "needs a CONTACT.MB_MB, MB_FE or FE_FE (" + ix_.deck().where(*c) + " is " + c->keyword + ")");
        o.contact = contact_index_.at(c);
        const std::string filter = ix_.str(r, "FILTER");
        o.filter = filter == "NONE" ? "" : filter;
        check_output_name(r, o.name);
        m_.contact_outputs.push_back(std::move(o));
    }

    void check_not_locked(const Record& r, int ji) {
        if (!m_.joints[static_cast<size_t>(ji)].locked) return;
        if (lock_by_load_case_[ji] && !locked_in_system_[ji]) {
            // A load case holds an included system's joint from the root (a component test's
            // fixture): the system's own restraint on it stays, inert while the joint is locked.
            // A system that locks its own restrained joint is still the error below, whatever
            // the root does.
            warn(r, "JOINT", "the joint is locked by the load case's INITIAL.JOINT_STATUS STATUS=\"LOCK\" (" +
                                 ix_.deck().where(*lock_record_.at(ji)) + "): this restraint does nothing while it is locked");
            return;
        }
        ix_.fail(r, "JOINT", "the joint is locked by INITIAL.JOINT_STATUS STATUS=\"LOCK\" (" +
                                 ix_.deck().where(*lock_record_.at(ji)) +
                                 "): it cannot move, so a restraint on it does nothing; remove the restraint or the lock");
    }

    void restraint(const Record& r) {
        Restraint R;
        R.name = ix_.path_of(r);
        R.loc = r.loc;
        const std::string& k = r.keyword;
        if (k == "RESTRAINT.JOINT") {
            R.kind = RestraintKind::Joint;
            R.joint = joint_index_.at(ix_.ref(r, "JOINT"));
            check_not_locked(r, R.joint);
            const Joint& jt = m_.joints[static_cast<size_t>(R.joint)];
            const auto& dofs = joint_dofs(jt.type);
            for (size_t n = 0; n < 6; ++n) {
                const std::string attr = "Q" + std::to_string(n + 1) + "_CHAR";
                if (!r.find(attr)) continue;
                if (n >= dofs.size())
                    ix_.fail(r, attr, std::string(joint_type_keyword(jt.type)) + " \"" + leaf(jt.name) + "\" has " +
                                          (dofs.empty() ? std::string("no coordinates")
                                                        : std::to_string(dofs.size()) + " coordinate" + (dofs.size() > 1 ? "s" : "") +
                                                              " (" + dof_list(jt.type) + ")") +
                                          ": " + attr + " is for coordinate " + std::to_string(n + 1) + ", which it does not have");
                RestraintComponent c;
                c.dof = dofs[n];
                c.characteristic = characteristic_ref(r, attr.c_str());
                c.loc = r.loc;
                R.components.push_back(c);
            }
            if (R.components.empty())
                ix_.fail(r, "", "needs at least one Qn_CHAR (a CHARACTERISTIC.LOAD on coordinate n of the joint: " +
                                    dof_list(jt.type) + ")");
        } else if (k == "RESTRAINT.SIX_DOF") {
            R.kind = RestraintKind::SixDof;
            R.joint = joint_index_.at(ix_.ref(r, "JOINT"));
            check_not_locked(r, R.joint);
            std::array<std::array<const Record*, 6>, 2> claimed{};   // [damping][dof]
            for (const Record* c : ix_.children(r, "COMP_SIX_DOF")) {
                RestraintComponent comp;
                comp.loc = c->loc;
                comp.dof = dof_index(ix_.str(*c, "DOF_TYPE"));
                comp.damping = ix_.str(*c, "LOAD_TYPE") == "DAMPING";
                comp.characteristic = characteristic_ref(*c, "CHAR");
                const std::string cd = ix_.str(*c, "COUPLING_DOF");
                comp.coupled_dof = cd == "NONE" ? -1 : dof_index(cd);
                if (comp.coupled_dof == comp.dof)
                    ix_.fail(*c, "COUPLING_DOF", "must name another coordinate than DOF_TYPE (the two form the resultant)");
                if (comp.coupled_dof >= 0 && (comp.coupled_dof < 3) != (comp.dof < 3))
                    ix_.fail(*c, "COUPLING_DOF", "couples a translation with a rotation: a resultant is of two translations "
                                                 "(shear) or two rotations (bending)");
                if (comp.damping &&
                    m_.characteristics[static_cast<size_t>(comp.characteristic)].hysteresis != Hysteresis::None)
                    ix_.fail(*c, "CHAR", "a LOAD_TYPE=\"DAMPING\" component's characteristic is a function of the rate: it "
                                         "cannot have a HYS_MODEL");
                const char* type = comp.damping ? "DAMPING" : "ELASTIC";
                for (int d : {comp.dof, comp.coupled_dof}) {
                    if (d < 0) continue;
                    const Record*& owner = claimed[comp.damping ? 1 : 0][static_cast<size_t>(d)];
                    if (owner)
                        ix_.fail(*c, d == comp.dof ? "DOF_TYPE" : "COUPLING_DOF",
                                 std::string(dof_name(d)) + " already has a LOAD_TYPE=\"" + type + "\" component (" +
                                     ix_.deck().where(*owner) + "); a coordinate takes one component of each type");
                    owner = c;
                }
                R.components.push_back(comp);
            }
            if (R.components.empty())
                ix_.fail(r, "", "needs COMP_SIX_DOF children (DOF_TYPE, LOAD_TYPE, CHAR) giving its components");
            if (m_.joints[static_cast<size_t>(R.joint)].type == JointType::Brac)
                warn(r, "JOINT", "the joint is a bracket: its two frames never move relative to each other, the restraint does nothing");
        } else if (k == "RESTRAINT.JOINT_STOP") {
            joint_stop(r, R);
        } else if (k == "RESTRAINT.CARDAN") {
            R.kind = RestraintKind::Cardan;
            const char* attrs[2] = {"CRDSYS_1", "CRDSYS_2"};
            const Record* c[2];
            for (int e = 0; e < 2; ++e) {
                c[e] = ix_.ref(r, attrs[e]);
                R.body[static_cast<size_t>(e)] = body_ref(*c[e], "BODY");
                R.frame[static_cast<size_t>(e)] = frame_of(*c[e]);
            }
            if (R.body[0] == R.body[1]) {
                const std::string owner = R.body[0] < 0 ? std::string("reference space")
                                                        : "body (\"" + m_.bodies[static_cast<size_t>(R.body[0])].name + "\")";
                ix_.fail(r, "CRDSYS_2", "is on the same " + owner + " as CRDSYS_1 (" + ix_.deck().where(*c[0]) +
                                            "): the angles between the two frames never change; a Cardan restraint "
                                            "connects frames on two bodies");
            }
            axis_components(r, R, {"R1_CHAR", "R2_CHAR", "R3_CHAR"}, R1);
        } else if (k == "RESTRAINT.POINT") {
            R.kind = RestraintKind::Point;
            const Record* ends[2] = {ix_.child(r, "POINT_OBJECT_1.MB"), ix_.child(r, "POINT_OBJECT_2.MB")};
            if (!ends[0] || !ends[1])
                ix_.fail(r, "", std::string("needs a ") + (ends[0] ? "POINT_OBJECT_2.MB" : "POINT_OBJECT_1.MB") + " child giving its " +
                                    (ends[0] ? "second" : "first") + " point (BODY and POS, or POINT)");
            for (int e = 0; e < 2; ++e) point_of(*ends[e], R.body[static_cast<size_t>(e)], R.point[static_cast<size_t>(e)]);
            if (R.body[0] == R.body[1])
                ix_.fail(*ends[1], "", std::string("both points are ") +
                                           (R.body[0] < 0 ? std::string("fixed in the reference space")
                                                          : "on body \"" + m_.bodies[static_cast<size_t>(R.body[0])].name + "\"") +
                                           " (as POINT_OBJECT_1.MB at " + ix_.deck().where(*ends[0]) +
                                           "): the vector between them never changes; a point restraint connects two bodies");
            R.body_axes = ix_.str(r, "CRDSYS") == "OBJECT_1";
            axis_components(r, R, {"X_CHAR", "Y_CHAR", "Z_CHAR"}, D1);
        } else {   // RESTRAINT.KELVIN
            R.kind = RestraintKind::Kelvin;
            const Record* ends[2] = {ix_.child(r, "POINT_OBJECT_1.MB"), ix_.child(r, "POINT_OBJECT_2.MB")};
            if (!ends[0] || !ends[1])
                ix_.fail(r, "", std::string("needs ") + (ends[0] ? "a POINT_OBJECT_2.MB" : "a POINT_OBJECT_1.MB") +
                                    " child giving its " + (ends[0] ? "second" : "first") + " end (BODY and POS, or POINT)");
            for (int e = 0; e < 2; ++e) point_of(*ends[e], R.body[static_cast<size_t>(e)], R.point[static_cast<size_t>(e)]);
            if (R.body[0] == R.body[1] && (R.point[0] - R.point[1]).norm() <= 1e-12)
                ix_.fail(*ends[1], "", std::string("both ends are the same point (") +
                                           (R.body[0] < 0 ? std::string("of the reference space")
                                                          : "of body \"" + m_.bodies[static_cast<size_t>(R.body[0])].name + "\"") +
                                           ", POS " + fmt(R.point[0].x()) + " " + fmt(R.point[0].y()) + " " + fmt(R.point[0].z()) +
                                           ", as POINT_OBJECT_1.MB at " + ix_.deck().where(*ends[0]) +
                                           "): the spring has no length and no direction");
            if (R.body[0] < 0 && R.body[1] < 0)
                warn(r, "", "both ends are fixed in the reference space: the spring never changes length");
            const bool has_char = r.find("CHAR") != nullptr, has_k = r.find("STIFFNESS") != nullptr;
            if (has_char && has_k)
                ix_.fail(r, "STIFFNESS", "give either STIFFNESS (a linear spring, N/m) or CHAR (a CHARACTERISTIC.LOAD), not both");
            if (!has_char && !has_k)
                ix_.fail(r, "", "needs CHAR (a CHARACTERISTIC.LOAD: force against elongation) or STIFFNESS (N/m)");
            RestraintComponent c;
            c.dof = 0;
            c.characteristic = has_char ? characteristic_ref(r, "CHAR") : -1;
            c.stiffness = has_k ? ix_.real(r, "STIFFNESS") : 0;
            c.damp_coef = ix_.real(r, "DAMP_COEF");
            c.loc = r.loc;
            R.components.push_back(c);
            R.length0 = r.find("LENGTH_0") ? ix_.real(r, "LENGTH_0") : -1;
        }
        restraint_index_[&r] = static_cast<int>(m_.restraints.size());
        m_.restraints.push_back(std::move(R));
    }

    // A restraint end or a point of application: BODY and POS in place, or POINT naming a POINT_OBJECT.MB.
    void point_of(const Record& p, int& body, Vec3& pos) {
        const Record* src = &p;
        if (const Record* named = ix_.ref(p, "POINT")) {
            if (p.find("BODY") || p.find("POS"))
                ix_.fail(p, "POINT", "give either POINT (a POINT_OBJECT.MB) or BODY and POS, not both");
            src = named;
        }
        body = body_ref(*src, "BODY");
        auto x = ix_.vec3(*src, "POS");
        pos = Vec3(x[0], x[1], x[2]);
    }

    // One component per given attribute (CARDAN R1..R3_CHAR, POINT X..Z_CHAR), on Dofs first, first + 1, ...
    void axis_components(const Record& r, Restraint& R, std::array<const char*, 3> attrs, int first) {
        for (int i = 0; i < 3; ++i) {
            if (!r.find(attrs[static_cast<size_t>(i)])) continue;
            RestraintComponent c;
            c.dof = first + i;
            c.characteristic = characteristic_ref(r, attrs[static_cast<size_t>(i)]);
            c.loc = r.loc;
            R.components.push_back(c);
        }
        if (R.components.empty())
            ix_.fail(r, "", std::string("needs at least one of ") + attrs[0] + " " + attrs[1] + " " + attrs[2] +
                                " (a CHARACTERISTIC.LOAD per axis)");
    }

    // RESTRAINT.JOINT_STOP (docs/theory-restraints.md section 4.2).
    void joint_stop(const Record& r, Restraint& R) {
        R.kind = RestraintKind::JointStop;
        R.joint = joint_index_.at(ix_.ref(r, "JOINT"));
        check_not_locked(r, R.joint);
        const Joint& jt = m_.joints[static_cast<size_t>(R.joint)];
        RestraintComponent c;
        c.loc = r.loc;
        c.stop = true;
        c.dof = dof_index(ix_.str(r, "DOF"));
        if (!has_dof(jt.type, c.dof))
            ix_.fail(r, "DOF", std::string(joint_type_keyword(jt.type)) + " \"" + leaf(jt.name) + "\" has coordinates " +
                                   dof_list(jt.type) + "; " + dof_name(c.dof) + " is not one of them");
        const bool has_min = r.find("MIN") != nullptr, has_max = r.find("MAX") != nullptr;
        if (!has_min && !has_max)
            ix_.fail(r, "", "needs MIN or MAX (or both): the ends of the range of motion of " + std::string(dof_name(c.dof)));
        constexpr double inf = std::numeric_limits<double>::infinity();
        c.stop_min = has_min ? ix_.real(r, "MIN") : -inf;
        c.stop_max = has_max ? ix_.real(r, "MAX") : inf;
        if (has_min && has_max && !(c.stop_min < c.stop_max))
            ix_.fail(r, "MAX", "must be greater than MIN=\"" + fmt(c.stop_min) + "\": the range of motion [MIN, MAX] is empty");
        c.characteristic = characteristic_ref(r, "CHAR");
        // The load must start from zero at contact and grow with the penetration on both sides
        // (it pushes the joint back into its range; a decreasing stop would pull it in).
        const Record* chr = ix_.ref(r, "CHAR");
        const Record* lf = ix_.ref(*chr, "LOAD_FUNC");
        const FunctionXY& L = m_.functions[static_cast<size_t>(function_index_.at(lf))];
        const int i = first_descent(L, false);
        if (i >= 0)
            ix_.fail(r, "CHAR", "a stop's characteristic must not decrease (it pushes the joint back into its range): "
                                "CHARACTERISTIC.LOAD \"" + chr->name() + "\" has LOAD_FUNC \"" + lf->name() +
                                    "\", which decreases from " + function_row(*lf, static_cast<size_t>(i - 1)) + " to " +
                                    function_row(*lf, static_cast<size_t>(i)));
        const double scale = std::max(1.0, *std::max_element(L.y.begin(), L.y.end()) - *std::min_element(L.y.begin(), L.y.end()));
        if (std::abs(L(0.0)) > 1e-12 * scale)
            ix_.fail(r, "CHAR", "a stop's characteristic must give zero load at zero penetration (the load starts at contact): "
                                "CHARACTERISTIC.LOAD \"" + chr->name() + "\" has LOAD_FUNC \"" + lf->name() + "\" = " + fmt(L(0.0)) + " at 0");
        const double q0 = jt.q0[static_cast<size_t>(c.dof)];
        if (q0 < c.stop_min || q0 > c.stop_max)
            warn(r, "", std::string("the initial ") + dof_name(c.dof) + " = " + fmt(q0) + " of the joint lies outside the range [" +
                            (has_min ? fmt(c.stop_min) : std::string("-inf")) + ", " + (has_max ? fmt(c.stop_max) : std::string("inf")) +
                            "]: the stop starts loaded");
        R.components.push_back(c);
    }

    void point_load(const Record& r) {
        PointLoad L;
        L.name = ix_.path_of(r);
        L.loc = r.loc;
        const Record* p = ix_.child(r, "POINT_OBJECT_1.MB");
        if (!p) ix_.fail(r, "", "needs a POINT_OBJECT_1.MB child giving the body and the point of application (BODY and POS, or POINT)");
        point_of(*p, L.body, L.point);
        if (L.body < 0)
            ix_.fail(*p, p->find("POINT") ? "POINT" : "BODY",
                     "the point of application must be on a body (a point of the reference space cannot be loaded): give BODY");
        static const char* f[3] = {"FX_FUNC", "FY_FUNC", "FZ_FUNC"};
        static const char* mo[3] = {"MX_FUNC", "MY_FUNC", "MZ_FUNC"};
        bool any = false;
        for (size_t i = 0; i < 3; ++i) {
            L.force[i] = function_ref(r, f[i]);
            L.moment[i] = function_ref(r, mo[i]);
            any = any || L.force[i] >= 0 || L.moment[i] >= 0;
        }
        if (!any) ix_.fail(r, "", "needs at least one of FX_FUNC FY_FUNC FZ_FUNC MX_FUNC MY_FUNC MZ_FUNC (functions of time)");
        L.body_axes = ix_.str(r, "CRDSYS") == "OBJECT_1";
        m_.point_loads.push_back(std::move(L));
    }

    void body_rel_output(const Record& r) {
        BodyRelOutput o;
        o.name = r.name();
        o.loc = r.loc;
        static const std::map<std::string, BodySignal> sig = {
            {"LIN_ACC", BodySignal::LinAcc}, {"LIN_VEL", BodySignal::LinVel}, {"LIN_DISP", BodySignal::LinDisp},
            {"LIN_POS", BodySignal::LinPos}};
        o.signal = sig.at(ix_.str(r, "SIGNAL_TYPE"));
        o.frame = ix_.str(r, "CRDSYS") == "OBJECT_1" ? OutputFrame::Body : OutputFrame::RefSpace;
        const std::string filter = ix_.str(r, "FILTER");
        o.filter = filter == "NONE" ? "" : filter;
        const Record* c1 = ix_.child(r, "CRDSYS_OBJECT_1.MB");
        const Record* c2 = ix_.child(r, "CRDSYS_OBJECT_2.MB");
        if (!c1 || !c2)
            ix_.fail(r, "", std::string("needs a ") + (c1 ? "CRDSYS_OBJECT_2.MB child (the body and point that moves: BODY, POS)"
                                                          : "CRDSYS_OBJECT_1.MB child (the frame the motion is measured from: BODY, POS, "
                                                            "ORIENT; without BODY the reference space)"));
        o.body[0] = body_ref(*c1, "BODY");
        o.frame1 = frame_of(*c1);
        o.body[1] = body_ref(*c2, "BODY");
        const auto p = ix_.vec3(*c2, "POS");
        o.point2 = Vec3(p[0], p[1], p[2]);
        if (c2->find("ORIENT")) warn(*c2, "ORIENT", "is not used: OUTPUT_BODY_REL measures the point of CRDSYS_OBJECT_2.MB");
        if (o.body[0] == o.body[1])
            warn(r, "", "both frames are on the same body: the relative motion is constant (give CRDSYS_OBJECT_1.MB on another body)");
        check_output_name(r, o.name);
        m_.body_rel_outputs.push_back(std::move(o));
    }

    void restraint_output(const Record& r) {
        RestraintOutput o;
        o.name = r.name();
        o.loc = r.loc;
        o.restraint = restraint_index_.at(ix_.ref(r, "RESTRAINT"));
        check_output_name(r, o.name);
        m_.restraint_outputs.push_back(std::move(o));
    }


    void check_output_name(const Record& r, const std::string& name) {
        if (name == "time") ix_.fail(r, "NAME", "\"time\" is reserved for the time axis of /time_history");
    }

    const DeckIndex& ix_;
    Model m_;
    std::unordered_map<const Record*, int> function_index_, body_index_, joint_index_, system_index_;
    std::unordered_map<const Record*, int> characteristic_index_, restraint_index_;
    std::unordered_map<const Record*, int> surface_index_, contact_index_, fe_surface_index_;
    FeGroups fe_groups_;
    std::map<std::pair<int, int>, int> combined_index_;   // (master, slave characteristic) -> COMBINED
    std::unordered_map<int, const Record*> lock_record_;   // joint -> its INITIAL.JOINT_STATUS LOCK
    std::unordered_map<int, bool> lock_by_load_case_;      // joint -> locked from the root (a load case's fixture)
    std::unordered_map<int, bool> locked_in_system_;       // joint -> locked by an INITIAL.JOINT_STATUS inside a system
};

}  // namespace

Model compile(const DeckIndex& index) { return Compiler(index).run(); }

Model compile_file(const std::string& path) {
    parser::Deck deck = parser::read_deck(path);
    parser::DeckIndex index(deck);
    return compile(index);
}

const std::vector<std::string>& compiled_keywords() {
    static const std::vector<std::string> all = [] {
        std::vector<std::string> k = kCompiled;
        k.insert(k.end(), compiled_fe_keywords().begin(), compiled_fe_keywords().end());
        return k;
    }();
    return all;
}

}  // namespace occ::solver
