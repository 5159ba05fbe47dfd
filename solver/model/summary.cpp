#include "solver/model/summary.hpp"

#include <cstdio>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_quality.hpp"
#include "solver/mb/multibody.hpp"

namespace occ::solver {

namespace {
std::string f(const char* fmt, double v) {
    char b[64];
    std::snprintf(b, sizeof b, fmt, v);
    return b;
}
std::string leaf(const std::string& path) { return path.substr(path.rfind('/') + 1); }

// Each part's worst element shape (solver/fe/mesh_quality.hpp) and a warning for a badly shaped
// one. Common crash-model quality criteria ask for a scaled Jacobian above about 0.3-0.5 and an
// aspect ratio below 5-10; below 0.2 or above 10 an element is badly shaped, not merely off
// target (and it is usually the one that sets the time step or inverts first), so only that is
// flagged.
void quality_summary(const fe::FeModel& F, std::ostringstream& o) {
    constexpr double kMinJacobian = 0.2, kMaxAspect = 10;
    const std::vector<fe::PartQuality> rows = fe::part_quality(F);
    if (rows.empty()) return;
    o << "  mesh quality (worst per part: scaled Jacobian, aspect ratio, element ids)\n";
    o << "    part                                   elements  scaled Jacobian (element)  aspect ratio (element)\n";
    for (const fe::PartQuality& q : rows) {
        const std::string& name = F.parts[static_cast<std::size_t>(q.part)].name;
        char line[512];
        std::snprintf(line, sizeof line, "    %-38s %8d  %-26s %s\n", name.c_str(), q.elements,
                      (f("%.4g", q.worst_jacobian) + " (" + std::to_string(q.worst_jacobian_element_id) + ")").c_str(),
                      (f("%.4g", q.worst_aspect) + " (" + std::to_string(q.worst_aspect_element_id) + ")").c_str());
        o << line;
        if (q.worst_jacobian < kMinJacobian)
            o << "    warning: " << leaf(name) << ": element " << q.worst_jacobian_element_id << " has scaled Jacobian "
              << f("%.4g", q.worst_jacobian) << " (below " << f("%g", kMinJacobian) << ": badly shaped)\n";
        if (q.worst_aspect > kMaxAspect)
            o << "    warning: " << leaf(name) << ": element " << q.worst_aspect_element_id << " has aspect ratio "
              << f("%.4g", q.worst_aspect) << " (above " << f("%g", kMaxAspect) << ": badly shaped)\n";
    }
}

// Parts, masses, supports, the stable step and each part's ten critical elements, and the
// inertia compensation table (issue: "check lists the ten critical elements of each part").
void fe_summary(const Model& m, std::ostringstream& o) {
    const fe::FeModel& F = m.fe;
    if (F.empty()) {
        o << "\nfinite elements: none in this deck\n";
        return;
    }
    std::size_t elements = 0;
    for (const auto& b : F.blocks) elements += static_cast<std::size_t>(b.count);
    o << "\nfinite elements: " << F.models.size() << " FE model(s), " << F.node_count() << " nodes, " << elements
      << " elements, " << F.parts.size() << " parts\n";
    // Per part: elements, mass (lumped, with what mass scaling added), the critical steps.
    struct Crit {
        double dt;
        int id;
    };
    std::vector<std::vector<Crit>> crit(F.parts.size());
    std::vector<std::size_t> count(F.parts.size(), 0);
    std::vector<double> mass(F.parts.size(), 0.0), added(F.parts.size(), 0.0);
    std::vector<std::string> forms(F.parts.size());
    double dt_min = INFINITY;
    std::vector<double> model_dt(F.models.size(), INFINITY);   // each FE model's smallest step
    for (int bi = 0; bi < static_cast<int>(F.blocks.size()); ++bi) {
        const fe::KernelContext ctx = fe::kernel_context(F, m.functions, bi);
        const auto p = static_cast<std::size_t>(ctx.block.part);
        count[p] += static_cast<std::size_t>(ctx.block.count);
        forms[p] += std::string(forms[p].empty() ? "" : ", ") + fe::formulation_name(ctx.block.formulation);
        for (int e = 0; e < ctx.block.count; ++e)
            mass[p] += ctx.material.density * fe::element_volume(ctx, e, F.x0.data());
        if (ctx.part.rigid || ctx.block.inert) continue;   // no time step of their own
        fe::BlockState bs;
        fe::init_block_state(ctx, F.x0.data(), bs);
        fe::initial_time_steps(ctx, F.x0.data(), bs);
        for (int e = 0; e < ctx.block.count; ++e) {
            const double dt = fe::scaled_step(ctx.block, e, bs.dt_crit[static_cast<std::size_t>(e)]);
            crit[p].push_back({dt, ctx.block.ids[static_cast<std::size_t>(e)]});
            dt_min = std::min(dt_min, dt);
            double& md = model_dt[static_cast<std::size_t>(ctx.part.fe_model)];
            md = std::min(md, dt);
        }
        if (!ctx.block.mass_scale.empty())
            for (int e = 0; e < ctx.block.count; ++e)
                added[p] += (ctx.block.mass_scale[static_cast<std::size_t>(e)] - 1) * ctx.material.density *
                            fe::element_volume(ctx, e, F.x0.data());
    }
    o << "  part                                   elements  formulation              mass [kg]   smallest step [s]\n";
    for (std::size_t p = 0; p < F.parts.size(); ++p) {
        double smallest = INFINITY;
        for (const Crit& c : crit[p]) smallest = std::min(smallest, c.dt);
        char line[512];
        std::snprintf(line, sizeof line, "  %-38s %8zu  %-24s %-11.5g %s\n", F.parts[p].name.c_str(), count[p], forms[p].c_str(),
                      mass[p], F.parts[p].rigid ? "rigid (moves with its support)"
                                              : std::isfinite(smallest) ? f("%.4g", smallest).c_str()
                                                                        : "inside a RIGID_ELEMENT (no step of its own)");
        o << line;
    }
    for (std::size_t p = 0; p < F.parts.size(); ++p)
        if (added[p] > 0)
            o << "  mass scaling (MIN_STEP): " << leaf(F.parts[p].name) << " +" << f("%.4g", added[p]) << " kg ("
              << f("%.3g", 100 * added[p] / mass[p]) << " % of its mass)\n";
    // Each FE model its own cycles per multibody step by its elements: its stable step x its
    // REDUCTION_FACTOR, at least its NR_OF_CYCLES (what the run takes, contacts included, is
    // coupling_summary's, solver/coupling.hpp).
    for (std::size_t mi = 0; mi < F.models.size(); ++mi) {
        const fe::FeModelInfo& info = F.models[mi];
        o << "  FE model " << leaf(info.name) << ", by its elements: ";
        if (!std::isfinite(model_dt[mi])) {
            o << "nothing deformable, 1 cycle per step\n";
            continue;
        }
        const double own = info.own_step(model_dt[mi]);
        const long cycles = std::max({1L, static_cast<long>(std::ceil(m.control.time_step / own * (1 - 1e-12))),
                                      static_cast<long>(info.cycles)});
        o << "stable step " << f("%.4g", model_dt[mi]) << " s x REDUCTION_FACTOR " << f("%g", info.reduction_factor) << " = "
          << f("%.4g", info.reduction_factor * model_dt[mi]) << " s"
          << (own < info.reduction_factor * model_dt[mi] ? ", MAX_STEP " + f("%g", info.max_step) + " s" : std::string())
          << "; multibody step " << f("%g", m.control.time_step) << " s -> " << cycles << " FE cycles per step"
          << (info.cycles > 0 ? " (NR_OF_CYCLES " + std::to_string(info.cycles) + ")" : std::string()) << "\n";
    }
    // CONTROL_FE_MODEL INITIAL_MOTION: the models whose free nodes start moving with a body.
    std::vector<long> free_nodes(F.models.size(), 0);
    for (std::size_t n = 0; n < F.node_ids.size(); ++n)
        if (n >= F.node_supported.size() || !F.node_supported[n]) ++free_nodes[static_cast<std::size_t>(F.node_model[n])];
    mb::MbState start;
    bool started = false;
    for (std::size_t mi = 0; mi < F.models.size(); ++mi) {
        const int b = F.models[mi].initial_motion_body;
        if (b < 0 || free_nodes[mi] == 0) continue;
        if (!started) mb::init(m, start), started = true;
        const Vec3& v = start.body_vel[static_cast<std::size_t>(b)];
        const Vec3& w = start.body_omega[static_cast<std::size_t>(b)];
        if (v.norm() == 0 && w.norm() == 0) continue;
        o << "  FE model " << leaf(F.models[mi].name) << ": its " << free_nodes[mi] << " free nodes start with body "
          << leaf(m.bodies[static_cast<std::size_t>(b)].name) << " (" << f("%.4g", v.norm()) << " m/s, "
          << f("%.4g", w.norm()) << " rad/s; CONTROL_FE_MODEL INITIAL_MOTION)\n";
    }

    if (std::isfinite(dt_min)) {
        o << "  ten critical elements per part (element id: stable step [s])\n";
        for (std::size_t p = 0; p < F.parts.size(); ++p) {
            if (crit[p].empty()) continue;
            auto& c = crit[p];
            const std::size_t k = std::min<std::size_t>(10, c.size());
            std::partial_sort(c.begin(), c.begin() + static_cast<long>(k), c.end(),
                              [](const Crit& a, const Crit& b) { return a.dt < b.dt || (a.dt == b.dt && a.id < b.id); });
            o << "    " << leaf(F.parts[p].name) << ":";
            for (std::size_t i = 0; i < k; ++i) o << " " << c[i].id << ": " << f("%.4g", c[i].dt);
            o << "\n";
        }
    }
    quality_summary(F, o);
    if (!F.supports.empty()) {
        o << "  supports (nodes moving with a body; their mass is the body's)\n";
        for (const auto& s : F.supports) {
            double sm = 0;
            for (int n : s.nodes) sm += F.mass[static_cast<std::size_t>(n)];
            o << "    " << s.nodes.size() << " nodes, " << f("%.5g", sm) << " kg -> "
              << (s.body < 0 ? std::string("(reference space)") : m.bodies[static_cast<std::size_t>(s.body)].name) << "\n";
        }
    }
    if (!F.rigid_elements.empty()) {
        o << "  rigid elements (RIGID_ELEMENT; those sharing nodes are one)\n";
        for (const auto& r : F.rigid_elements) {
            double rm = 0;
            Vec3 c = Vec3::Zero();
            for (int n : r.nodes) {
                const auto i = static_cast<std::size_t>(n);
                rm += F.mass[i];
                c += F.mass[i] * Vec3(F.x0[3 * i], F.x0[3 * i + 1], F.x0[3 * i + 2]);
            }
            if (rm > 0) c /= rm;
            for (int k = 0; k < 3; ++k)
                if (std::abs(c[k]) < 1e-12 * c.norm()) c[k] = 0;   // round-off of a symmetric mesh
            std::string merged;
            for (const auto& other : r.merged) merged += " + " + leaf(other);
            o << "    " << r.name << merged << ": " << r.nodes.size() << " nodes, " << f("%.5g", rm) << " kg, centre of mass "
              << f("%.5g", c.x()) << " " << f("%.5g", c.y()) << " " << f("%.5g", c.z()) << " m, "
              << (r.free ? std::string("free")
                         : "on " + (r.body < 0 ? std::string("(reference space)") : m.bodies[static_cast<std::size_t>(r.body)].name))
              << "\n";
        }
    }
    bool any = false;
    for (const Body& b : m.bodies) any = any || b.compensate;
    if (!any) return;
    o << "\ninertia compensation (COMPENSATE=ON: target = the deck's segment values; achieved = own + FE: the supported nodes\n"
         "and the free nodes of the body's partly supported parts)\n";
    o << "  body                           quantity     target        achieved      difference    own           FE\n";
    for (const Body& b : m.bodies) {
        if (!b.compensate) continue;
        auto row = [&](const char* q, double target, double achieved, double own, double fev) {
            char line[512];
            std::snprintf(line, sizeof line, "  %-30s %-12s %-13.6g %-13.6g %-13.3g %-13.6g %-13.6g\n", b.name.c_str(), q,
                          target, achieved, achieved - target, own, fev);
            o << line;
        };
        // Achieved: own and FE recombined here, independently of the compiler's subtraction.
        const MassProperties fe = combine(b.fe, b.fe_attached, +1);
        const double M = b.own.mass + fe.mass;
        const Vec3 c = M > 0 ? Vec3((b.own.mass * b.own.com + fe.mass * fe.com) / M) : Vec3::Zero();
        auto shift = [](double mp, const Vec3& r) { return Mat3(mp * (r.squaredNorm() * Mat3::Identity() - r * r.transpose())); };
        const Mat3 I = b.own.inertia + shift(b.own.mass, b.own.com - c) + fe.inertia + shift(fe.mass, fe.com - c);
        const MassProperties& target = b.target;
        row("mass [kg]", target.mass, M, b.own.mass, fe.mass);
        const char* axes[] = {"cog x [m]", "cog y [m]", "cog z [m]"};
        for (int k = 0; k < 3; ++k) row(axes[k], target.com[k], c[k], b.own.com[k], fe.com[k]);
        const char* in[] = {"Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Ixz"};
        const int r[] = {0, 1, 2, 0, 1, 0}, q[] = {0, 1, 2, 1, 2, 2};
        for (int k = 0; k < 6; ++k)
            row(in[k], target.inertia(r[k], q[k]), I(r[k], q[k]), b.own.inertia(r[k], q[k]), fe.inertia(r[k], q[k]));
    }
}

}  // namespace

std::string model_summary(const Model& m) {
    std::ostringstream o;
    o << "deck        " << m.deck_path << "\n";
    if (!m.run_id.empty()) o << "run id      " << m.run_id << "\n";
    const Control& c = m.control;
    o << "analysis    " << f("%g", c.time_start) << " .. " << f("%g", c.time_end) << " s, step " << f("%g", c.time_step)
      << " s, " << (c.method == IntegrationMethod::RungeKutta4 ? "RUNGE_KUTTA" : "EULER") << "\n";
    o << "output      every " << f("%g", c.output_step) << " s (kinematics every " << f("%g", c.output_step_ani) << " s)\n";
    o << "systems     " << m.systems.size() << ", bodies " << m.bodies.size() << ", joints " << m.joints.size()
      << ", functions " << m.functions.size() << ", outputs "
      << m.body_outputs.size() + m.body_rel_outputs.size() + m.joint_outputs.size() + m.constraint_outputs.size() +
             m.restraint_outputs.size() + m.fe_outputs.size() + m.contact_outputs.size()
      << "\n";
    for (std::size_t si = 0; si < m.systems.size(); ++si) {
        const auto& s = m.systems[si];
        double mass = 0, free = 0;
        for (int b : s.bodies) mass += m.bodies[b].mass;
        for (std::size_t n = 0; n < m.fe.node_ids.size(); ++n)
            if (!(!m.fe.node_supported.empty() && m.fe.node_supported[n]) &&
                m.fe.models[static_cast<std::size_t>(m.fe.node_model[n])].system == static_cast<int>(si))
                free += m.fe.mass[n];
        o << "\nsystem " << s.name << ": " << s.bodies.size() << " bodies, " << f("%.4g", mass) << " kg";
        if (free > 0) o << " (with their supported nodes); " << f("%.4g", mass + free) << " kg with the free FE nodes";
        o << "\n";
        o << "  joint                          type        parent -> child                          dofs\n";
        for (int j : s.joints) {
            const Joint& jt = m.joints[j];
            std::string parent = jt.parent < 0 ? "(reference space)" : m.bodies[jt.parent].name;
            std::string dofs;
            for (Dof d : joint_dofs(jt.type)) dofs += std::string(dofs.empty() ? "" : " ") + dof_name(d);
            if (jt.locked) dofs += " (locked)";
            char line[512];
            std::snprintf(line, sizeof line, "  %-30s %-11s %s -> %s  %s\n", jt.name.c_str(), joint_type_keyword(jt.type) + 6,
                          parent.c_str(), m.bodies[jt.child].name.c_str(), dofs.empty() ? "-" : dofs.c_str());
            o << line;
        }
        o << "  body                           mass [kg]   Ixx Iyy Izz [kg m^2]\n";
        for (int b : s.bodies) {
            const Body& body = m.bodies[b];
            char line[512];
            std::snprintf(line, sizeof line, "  %-30s %-11.5g %.4g %.4g %.4g\n", body.name.c_str(), body.mass,
                          body.inertia(0, 0), body.inertia(1, 1), body.inertia(2, 2));
            o << line;
        }
    }
    if (!m.motions.empty()) o << "\nprescribed motions: " << m.motions.size() << "\n";
    if (!m.restraints.empty()) {
        o << "\nrestraints: " << m.restraints.size() << " (characteristics: " << m.characteristics.size() << ")\n";
        for (const auto& r : m.restraints) o << "  " << r.name << "\n";
    }
    auto body_name = [&](int b) { return b < 0 ? std::string("(reference space)") : m.bodies[static_cast<std::size_t>(b)].name; };
    if (!m.body_outputs.empty() || !m.joint_outputs.empty() || !m.constraint_outputs.empty() ||
        !m.body_rel_outputs.empty() || !m.fe_outputs.empty() || !m.contact_outputs.empty()) {
        o << "\noutputs\n";
        for (const auto& b : m.body_outputs) o << "  " << b.name << "  (OUTPUT_BODY on " << body_name(b.body) << ")\n";
        for (const auto& b : m.body_rel_outputs)
            o << "  " << b.name << "  (OUTPUT_BODY_REL of " << body_name(b.body[1]) << " relative to " << body_name(b.body[0]) << ")\n";
        for (const auto& f : m.fe_outputs) {
            o << "  " << f.name << "  (OUTPUT_FE, " << f.parts.size() << " parts: energies";
            if (f.element_stress && f.stress_blocks.empty()) o << "; ELEMENT_STRESS=ON writes nothing: its parts are rigid or NULL";
            else if (f.element_stress) {
                std::size_t n = 0;
                for (int b : f.stress_blocks) n += static_cast<std::size_t>(m.fe.blocks[static_cast<std::size_t>(b)].count);
                o << "; element stress of " << n << " elements at every TIME_STEP_ANI frame, /fe/" << f.name;
            }
            o << ")\n";
        }
        for (const auto& j : m.joint_outputs) o << "  " << j.name << "  (OUTPUT_JOINT_DOF of " << m.joints[j.joint].name << ")\n";
        for (const auto& co : m.contact_outputs)
            o << "  " << co.name << "  (OUTPUT_CONTACT of " << m.contacts[static_cast<std::size_t>(co.contact)].name << ")\n";
        for (const auto& co : m.constraint_outputs)
            o << "  " << co.name << "  (OUTPUT_JOINT_CONSTRAINT of " << m.joints[co.joint].name << ", on the "
              << (co.on_child ? "child" : "parent") << ")\n";
    }
    fe_summary(m, o);
    o << "warnings: " << m.warnings.size() << "\n";
    return o.str();
}

}  // namespace occ::solver
