#include "solver/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "solver/mb/multibody.hpp"

namespace occ::solver {

namespace {

// The /mesh element type of a formulation (XDMF / VTK cell types).
const char* mesh_type(fe::Formulation f) {
    switch (f) {
        case fe::Formulation::Truss: return "bar2";
        case fe::Formulation::Membrane3:
        case fe::Formulation::Shell3: return "tri3";
        case fe::Formulation::Membrane4:
        case fe::Formulation::Shell4: return "quad4";
        case fe::Formulation::Tetra4: return "tet4";
        case fe::Formulation::Solid8Reduced:
        case fe::Formulation::Solid8Full: return "hex8";
    }
    return "?";
}

// The FE mesh as /mesh holds it (MADYMO's node orders are VTK's).
output::Mesh fe_mesh(const Model& model) {
    const fe::FeModel& F = model.fe;
    output::Mesh mesh;
    mesh.node_ids.assign(F.node_ids.begin(), F.node_ids.end());
    for (const fe::Part& p : F.parts) mesh.part_names.push_back(p.name);
    for (const fe::ElementBlock& b : F.blocks) {
        output::ElementBlock out;
        out.type = mesh_type(b.formulation);
        out.connectivity.assign(b.nodes.begin(), b.nodes.end());
        out.part.assign(static_cast<std::size_t>(b.count), b.part);
        out.element_ids.assign(b.ids.begin(), b.ids.end());
        mesh.blocks.push_back(std::move(out));
    }
    return mesh;
}

}  // namespace

const char* body_signal_unit(BodySignal s) {
    switch (s) {
        case BodySignal::LinAcc: return "m/s^2";
        case BodySignal::LinVel: return "m/s";
        case BodySignal::LinDisp:
        case BodySignal::LinPos: return "m";
        case BodySignal::AngAcc: return "rad/s^2";
        case BodySignal::AngVel: return "rad/s";
        case BodySignal::AngPos: return "rad";
    }
    return "";
}

const char* body_signal_name(BodySignal s) {
    static const char* names[] = {"LIN_ACC", "LIN_VEL", "LIN_DISP", "LIN_POS", "ANG_ACC", "ANG_VEL", "ANG_POS"};
    return names[static_cast<int>(s)];
}

namespace {

// Successive rotations about x, then the rotated y, then z (R = Rx Ry Rz), the angles of
// the deck's ORIENTATION.SUCCESSIVE_ROT and joint R1 R2 R3 conventions.
Vec3 xyz_angles(const Mat3& R) {
    double r2 = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
    double r1 = std::atan2(-R(1, 2), R(2, 2));
    double r3 = std::atan2(-R(0, 1), R(0, 0));
    return {r1, r2, r3};
}

// OUTPUT_BODY_REL: the point of body[1] relative to the origin of frame 1, r = p2 - o1, and its
// first two time derivatives, in reference axes; in frame 1's axes E (CRDSYS OBJECT_1) the
// components rho = E^T r and their derivatives, d/dt (E^T x) = E^T (x' - w x x):
//   rho' = E^T (r' - w x r),  rho'' = E^T (r'' - alpha x r - 2 w x r' + w x (w x r)).
mb::PointKinematics relative_kinematics(const Model& model, const mb::MbState& st, const BodyRelOutput& o) {
    const mb::PointKinematics k2 = mb::point_kinematics(model, st, o.body[1], o.point2);
    mb::PointKinematics k1{o.frame1.origin, Vec3::Zero(), Vec3::Zero()};
    Mat3 E = o.frame1.rot;
    Vec3 w = Vec3::Zero(), al = Vec3::Zero();
    if (o.body[0] >= 0) {
        const auto b = static_cast<size_t>(o.body[0]);
        k1 = mb::point_kinematics(model, st, o.body[0], o.frame1.origin);
        E = st.body_rot[b] * o.frame1.rot;
        w = st.body_omega[b];
        al = st.body_alpha[b];
    }
    const Vec3 r = k2.pos - k1.pos, rd = k2.vel - k1.vel, rdd = k2.acc - k1.acc;
    if (o.frame == OutputFrame::RefSpace) return {r, rd, rdd};
    return {E.transpose() * r, E.transpose() * (rd - w.cross(r)),
            E.transpose() * (rdd - al.cross(r) - 2 * w.cross(rd) + w.cross(w.cross(r)))};
}

std::string joint_units(JointType t) {
    std::string u;
    for (Dof d : joint_dofs(t)) u += std::string(u.empty() ? "" : " ") + (d <= D3 ? "m" : "rad");
    return u;
}

}  // namespace

Recorder::Recorder(const Model& model, output::RunWriter& writer, std::size_t expected_samples)
    : model_(model), writer_(writer) {
    for (const auto& o : model.body_outputs)
        writer.add_time_history(o.name, {"X", "Y", "Z", "RES"}, body_signal_unit(o.signal), body_signal_name(o.signal),
                                o.filter);
    for (const auto& o : model.body_rel_outputs)
        writer.add_time_history(o.name, {"X", "Y", "Z", "RES"}, body_signal_unit(o.signal), body_signal_name(o.signal),
                                o.filter);
    for (const auto& o : model.joint_outputs) {
        const Joint& j = model.joints[o.joint];
        std::vector<std::string> comps;
        for (Dof d : joint_dofs(j.type)) comps.push_back(dof_name(d));
        if (comps.empty()) continue;   // a bracket has no coordinate (the compiler warns)
        std::string units = joint_units(j.type);
        std::string suffix = o.signal == JointSignal::Velocity ? "/s" : o.signal == JointSignal::Acceleration ? "/s^2" : "";
        if (!suffix.empty()) {
            std::string u;
            for (Dof d : joint_dofs(j.type)) u += std::string(u.empty() ? "" : " ") + (d <= D3 ? "m" : "rad") + suffix;
            units = u;
        }
        const char* sig = o.signal == JointSignal::Velocity ? "VEL" : o.signal == JointSignal::Acceleration ? "ACC" : "POS";
        writer.add_time_history(o.name, comps, units, sig, "");
    }
    for (const auto& o : model.constraint_outputs)
        writer.add_time_history(o.name, {"X", "Y", "Z", "RES"}, o.torque ? "N*m" : "N", o.torque ? "TORQUE" : "FORCE",
                                o.filter);
    // OUTPUT_RESTRAINT: KELVIN "ELONG VEL FORCE"; JOINT / SIX_DOF three columns per
    // restrained coordinate, in the order D1 .. R3.
    for (const auto& o : model.restraint_outputs) {
        const Restraint& r = model.restraints[static_cast<size_t>(o.restraint)];
        std::vector<std::string> comps;
        std::string units;
        std::vector<int> cols;
        if (r.kind == RestraintKind::Kelvin) {
            comps = {"ELONG", "VEL", "FORCE"};
            units = "m m/s N";
            cols = {0};
        } else {
            std::array<bool, 6> used{};
            for (const auto& c : r.components) {
                used[static_cast<size_t>(c.dof)] = true;
                if (c.coupled_dof >= 0) used[static_cast<size_t>(c.coupled_dof)] = true;
            }
            for (int d = 0; d < 6; ++d) {
                if (!used[static_cast<size_t>(d)]) continue;
                const std::string n = dof_name(d);
                const bool tr = d <= D3;
                comps.push_back(n + (tr ? "_ELONG" : "_ANGLE"));
                comps.push_back(n + "_VEL");
                comps.push_back(n + (tr ? "_FORCE" : "_TORQUE"));
                units += std::string(units.empty() ? "" : " ") + (tr ? "m m/s N" : "rad rad/s N*m");
                cols.push_back(d);
            }
        }
        writer.add_time_history(o.name, comps, units, "RESTRAINT", "");
        restraint_columns_.push_back(std::move(cols));
    }
    // OUTPUT_FE: per part its elements' internal and hourglass energy.
    for (const auto& o : model.fe_outputs) {
        std::vector<std::string> comps;
        std::string units;
        for (int p : o.parts) {
            const std::string& path = model.fe.parts[static_cast<size_t>(p)].name;
            const std::string leaf = path.substr(path.rfind('/') + 1);
            comps.push_back(leaf + "_INTERNAL");
            comps.push_back(leaf + "_HOURGLASS");
            units += std::string(units.empty() ? "" : " ") + "J J";
        }
        writer.add_time_history(o.name, comps, units, "ENERGY", "");
    }
    // OUTPUT_CONTACT: the contact's resultant force on its slave surfaces.
    for (const auto& o : model.contact_outputs) writer.add_time_history(o.name, {"X", "Y", "Z", "RES"}, "N N N N", "FORCE", o.filter);
    // Columns the injury criteria read are also kept in memory (reserved: no allocation in the loop).
    for (const auto& inj : model.injuries)
        for (const auto& name : inj.outputs) {
            size_t col = 0;
            bool found = false;
            auto scan = [&](const std::string& n, size_t width) {
                if (!found && n == name) found = true;
                else if (!found) col += width;
            };
            for (const auto& o : model.body_outputs) scan(o.name, 4);
            for (const auto& o : model.body_rel_outputs) scan(o.name, 4);
            for (const auto& o : model.joint_outputs) scan(o.name, joint_dofs(model.joints[o.joint].type).size());
            for (const auto& o : model.constraint_outputs) scan(o.name, 4);
            static const char* comps[] = {"X", "Y", "Z", "RES"};
            for (int k = 0; k < 4; ++k) {
                bool dup = false;
                for (const auto& e : kept_) dup = dup || (e.output == name && e.component == comps[k]);
                if (!dup) kept_.push_back({name, comps[k], col + k, {}});
            }
        }
    for (auto& k : kept_) k.values.reserve(expected_samples + 2);
    if (!kept_.empty()) times_.reserve(expected_samples + 2);
    declare_element_stress();
    writer.declare_energy({"potential", "balance_error", "restraint_elastic", "restraint_hysteresis", "restraint_damping"});
    std::vector<std::string> names;
    for (const auto& b : model.bodies) names.push_back(b.name);
    writer.declare_kinematics(names, static_cast<std::size_t>(model.fe.node_count()));
    if (!model.fe.empty()) writer.set_mesh(fe_mesh(model));
    writer.set_expected_samples(expected_samples);
    writer.start();
    row_.assign(writer.time_history_columns(), 0.0);
    energy_.assign(writer.energy_kinds().size(), 0.0);
    fields_.assign(writer.kinematics_field_values(), std::numeric_limits<double>::quiet_NaN());
    positions_.assign(model.bodies.size() * 3, 0.0);
    quaternions_.assign(model.bodies.size() * 4, 0.0);
    initial_point_.assign(model.body_outputs.size(), Vec3::Zero());
    initial_rel_.assign(model.body_rel_outputs.size(), Vec3::Zero());
}

// OUTPUT_FE ELEMENT_STRESS=ON: /fe/<NAME>/<type>/{stress, von_mises, ...}, one row per element
// of /mesh/<type> (the elements of the parts not written stay NaN), sampled with the kinematics.
void Recorder::declare_element_stress() {
    const fe::FeModel& F = model_.fe;
    // The /mesh types in the writer's order (first appearance) and each block's first row there.
    std::vector<std::string> types;
    std::vector<std::size_t> type_rows, block_row(F.blocks.size(), 0);
    std::vector<int> block_type(F.blocks.size(), 0);
    for (std::size_t b = 0; b < F.blocks.size(); ++b) {
        const std::string type = mesh_type(F.blocks[b].formulation);
        const auto it = std::find(types.begin(), types.end(), type);
        const auto t = static_cast<std::size_t>(it - types.begin());
        if (it == types.end()) {
            types.push_back(type);
            type_rows.push_back(0);
        }
        block_type[b] = static_cast<int>(t);
        block_row[b] = type_rows[t];
        type_rows[t] += static_cast<std::size_t>(F.blocks[b].count);
    }
    std::size_t largest = 0;
    for (const auto& o : model_.fe_outputs) {
        if (!o.element_stress || o.stress_blocks.empty()) continue;
        std::string parts;
        for (int p : o.parts)
            if (!F.parts[static_cast<std::size_t>(p)].rigid)
                parts += (parts.empty() ? "" : " ") + F.parts[static_cast<std::size_t>(p)].name;
        for (std::size_t t = 0; t < types.size(); ++t) {
            bool any = false, shell = false, plastic = false;
            for (int b : o.stress_blocks) {
                if (block_type[static_cast<std::size_t>(b)] != static_cast<int>(t)) continue;
                const fe::ElementBlock& blk = F.blocks[static_cast<std::size_t>(b)];
                const fe::Part& part = F.parts[static_cast<std::size_t>(blk.part)];
                any = true;
                shell = shell || blk.formulation == fe::Formulation::Shell4 || blk.formulation == fe::Formulation::Shell3;
                plastic = plastic || F.materials[static_cast<std::size_t>(part.material)].kind == fe::MaterialKind::IsoPla;
            }
            if (!any) continue;
            const std::string g = "/fe/" + o.name + "/" + types[t];
            const std::vector<std::pair<std::string, std::string>> common = {{"time", "/kinematics/time"},
                                                                             {"mesh", "/mesh/" + types[t]}};
            auto with = [&](std::vector<std::pair<std::string, std::string>> a) {
                a.insert(a.end(), common.begin(), common.end());
                return a;
            };
            const char* comps = "XX YY ZZ XY YZ ZX";
            const std::size_t n = type_rows[t];
            StressBlock base;
            base.stress = writer_.add_kinematics_field(
                g + "/stress", n, 6, "Pa",
                with({{"components", comps}, {"frame", "global"},
                      {"description", "Cauchy stress, mean over the element's integration points (shells: through "
                                      "the thickness)"}}));
            base.von_mises = writer_.add_kinematics_field(
                g + "/von_mises", n, 0, "Pa", with({{"description", "von Mises stress of the mean stress"}}));
            if (shell) {
                base.bottom = writer_.add_kinematics_field(
                    g + "/stress_bottom", n, 6, "Pa",
                    with({{"components", comps}, {"frame", "global"},
                          {"description", "shells: the through-thickness linear part of the stress at z = -t/2 "
                                          "(others: the mean)"}}));
                base.top = writer_.add_kinematics_field(
                    g + "/stress_top", n, 6, "Pa",
                    with({{"components", comps}, {"frame", "global"},
                          {"description", "shells: the through-thickness linear part of the stress at z = +t/2 "
                                          "(others: the mean)"}}));
                base.von_mises_max = writer_.add_kinematics_field(
                    g + "/von_mises_max", n, 0, "Pa",
                    with({{"description", "shells: the larger von Mises stress of stress_bottom and stress_top"}}));
            }
            if (plastic)
                base.plastic = writer_.add_kinematics_field(
                    g + "/plastic_strain", n, 0, "1",
                    with({{"description", "MATERIAL.ISOPLA: equivalent plastic strain, mean over the points (0 for "
                                          "other materials)"}}));
            for (int b : o.stress_blocks) {
                if (block_type[static_cast<std::size_t>(b)] != static_cast<int>(t)) continue;
                const std::size_t r = block_row[static_cast<std::size_t>(b)];
                StressBlock sb = base;
                sb.block = b;
                sb.stress += 6 * r;
                sb.von_mises += r;
                if (shell) {
                    sb.bottom += 6 * r;
                    sb.top += 6 * r;
                    sb.von_mises_max += r;
                }
                if (plastic) sb.plastic += r;
                stress_blocks_.push_back(sb);
                largest = std::max(largest, static_cast<std::size_t>(F.blocks[static_cast<std::size_t>(b)].count));
            }
        }
        writer_.set_group_attribute("/fe/" + o.name, "parts", parts);
        writer_.set_group_attribute("/fe/" + o.name, "time", "/kinematics/time");
    }
    stress_scratch_.assign(largest * fe::kStressValues, 0.0);
}

void Recorder::begin(const mb::MbState& state, const mb::RestraintState* restraints) {
    for (size_t i = 0; i < model_.body_outputs.size(); ++i) {
        const auto& o = model_.body_outputs[i];
        initial_point_[i] = mb::point_kinematics(model_, state, o.body, o.point).pos;
    }
    for (size_t i = 0; i < model_.body_rel_outputs.size(); ++i)
        initial_rel_[i] = relative_kinematics(model_, state, model_.body_rel_outputs[i]).pos;
    initial_balance_ = 0;
    fill_energy(state, restraints);
    initial_balance_ = energy_[7];   // total - external at the start
}

void Recorder::sample_time_history(const mb::MbState& state, const mb::RestraintState* restraints) {
    size_t c = 0;
    auto put = [&](const Vec3& v) {
        row_[c++] = v.x();
        row_[c++] = v.y();
        row_[c++] = v.z();
        row_[c++] = v.norm();
    };
    for (size_t i = 0; i < model_.body_outputs.size(); ++i) {
        const auto& o = model_.body_outputs[i];
        const Mat3& R = state.body_rot[o.body];
        Vec3 v;
        switch (o.signal) {
            case BodySignal::LinAcc: v = mb::point_kinematics(model_, state, o.body, o.point).acc; break;
            case BodySignal::LinVel: v = mb::point_kinematics(model_, state, o.body, o.point).vel; break;
            case BodySignal::LinPos: v = mb::point_kinematics(model_, state, o.body, o.point).pos; break;
            case BodySignal::LinDisp: v = mb::point_kinematics(model_, state, o.body, o.point).pos - initial_point_[i]; break;
            case BodySignal::AngAcc: v = state.body_alpha[o.body]; break;
            case BodySignal::AngVel: v = state.body_omega[o.body]; break;
            case BodySignal::AngPos: {
                Vec3 a = xyz_angles(R);
                double angle = Eigen::AngleAxisd(R).angle();
                row_[c++] = a.x();
                row_[c++] = a.y();
                row_[c++] = a.z();
                row_[c++] = angle;
                continue;
            }
        }
        // OBJECT_1: components along the body's axes.
        put(o.frame == OutputFrame::Body ? Vec3(R.transpose() * v) : v);
    }
    for (size_t i = 0; i < model_.body_rel_outputs.size(); ++i) {
        const auto& o = model_.body_rel_outputs[i];
        const mb::PointKinematics k = relative_kinematics(model_, state, o);
        switch (o.signal) {
            case BodySignal::LinVel: put(k.vel); break;
            case BodySignal::LinAcc: put(k.acc); break;
            case BodySignal::LinDisp: put(k.pos - initial_rel_[i]); break;
            default: put(k.pos); break;
        }
    }
    for (const auto& o : model_.joint_outputs) {
        const Joint& j = model_.joints[o.joint];
        const auto& src = o.signal == JointSignal::Velocity     ? state.joint_vel[o.joint]
                          : o.signal == JointSignal::Acceleration ? state.joint_acc[o.joint]
                                                                  : state.joint_pos[o.joint];
        for (size_t k = 0; k < joint_dofs(j.type).size(); ++k) row_[c++] = src[k];
    }
    for (const auto& o : model_.constraint_outputs) {
        mb::JointLoad load = mb::joint_load(state, o.joint, o.on_child);
        put(o.torque ? load.torque : load.force);
    }
    for (size_t i = 0; i < model_.restraint_outputs.size(); ++i) {
        for (int d : restraint_columns_[i]) {
            const mb::RestraintValue* v =
                restraints ? &restraints->out[static_cast<size_t>(model_.restraint_outputs[i].restraint)][static_cast<size_t>(d)] : nullptr;
            row_[c++] = v ? v->deflection : 0.0;
            row_[c++] = v ? v->rate : 0.0;
            row_[c++] = v ? v->load : 0.0;
        }
    }
    for (const auto& o : model_.fe_outputs)
        for (int p : o.parts) {
            double internal = 0, hourglass = 0;
            for (std::size_t b = 0; fe_ && b < model_.fe.blocks.size(); ++b) {
                if (model_.fe.blocks[b].part != p) continue;
                for (double e : fe_->blocks[b].internal_energy) internal += e;
                for (double e : fe_->blocks[b].hourglass_energy) hourglass += e;
            }
            row_[c++] = internal;
            row_[c++] = hourglass;
        }
    for (const auto& o : model_.contact_outputs)
        put(contacts_ ? contact::contact_force(model_, *contacts_, o.contact) : Vec3::Zero());
    writer_.append_time_history_sample(state.time, row_);
    if (!kept_.empty()) {
        times_.push_back(state.time);
        for (auto& k : kept_) k.values.push_back(row_[k.column]);
    }
    fill_energy(state, restraints);
    writer_.append_energy(state.time, energy_);
}

const std::vector<double>& Recorder::kept(const std::string& output, const std::string& component) const {
    for (const auto& k : kept_)
        if (k.output == output && k.component == component) return k.values;
    throw std::out_of_range("recorder: " + output + "/" + component + " is not kept");
}

void Recorder::fill_energy(const mb::MbState& state, const mb::RestraintState* restraints) {
    const auto& e = state.energy;
    // The kernel's work_external includes the work of the restraint loads (they come
    // through its hook); restraints are internal: their work is taken out of the external
    // work and their energy (stored + dissipated) is the internal energy.
    mb::RestraintEnergies r;
    if (restraints) r = mb::restraint_energies(model_, *restraints);
    double internal = r.internal();
    // contact: like the restraints, internal; its energy is the work its forces took from the
    // bodies (in e.work_external) and from the FE nodes (the free nodes' share in
    // f.work_external; on supported nodes it reaches the bodies through the supports, whose
    // two sides cancel in the external work)
    const double contact_work = contacts_ ? contacts_->work : 0.0;
    double external = e.work_external - r.work - contact_work + e.work_motion;   // gravity is in the potential
    double kinetic = e.kinetic, hourglass = 0;
    if (fe_) {
        // The supports' loads are internal to the hybrid model: the work the bodies receive
        // through them (in e.work_external) and the work the FE models receive through the
        // supported nodes (work_prescribed) cancel but for the coupling's one-step lag.
        // Gravity on free FE nodes is external work (their potential is not tracked).
        const fe::FeEnergies f = fe::energies(model_.fe, *fe_);
        kinetic += f.kinetic;
        internal += f.internal;
        hourglass = f.hourglass;
        external += f.work_external + f.work_prescribed - (contacts_ ? contacts_->fe_work_free : 0.0);
    }
    const double contact = contacts_ ? contact::contact_energy(*contacts_) : 0.0;
    double total = kinetic + e.potential + internal + hourglass + contact;
    energy_[0] = kinetic;
    energy_[1] = internal;
    energy_[2] = hourglass;
    energy_[3] = contact;
    energy_[4] = external;
    energy_[5] = total;
    energy_[6] = e.potential;
    energy_[7] = total - external - initial_balance_;
    energy_[8] = r.elastic;
    energy_[9] = r.hysteresis;
    energy_[10] = r.damping;
}

void Recorder::sample_kinematics(const mb::MbState& state) {
    for (size_t b = 0; b < model_.bodies.size(); ++b) {
        for (int k = 0; k < 3; ++k) positions_[3 * b + k] = state.body_pos[b][k];
        const auto& q = state.body_quat[b];
        quaternions_[4 * b + 0] = q.w();
        quaternions_[4 * b + 1] = q.x();
        quaternions_[4 * b + 2] = q.y();
        quaternions_[4 * b + 3] = q.z();
    }
    if (fe_) {
        // OUTPUT_FE ELEMENT_STRESS=ON: the written blocks' element stress at this frame.
        for (const StressBlock& sb : stress_blocks_) {
            const auto b = static_cast<std::size_t>(sb.block);
            const std::size_t n = static_cast<std::size_t>(model_.fe.blocks[b].count);
            fe::element_stress(model_.fe, model_.functions, *fe_, sb.block,
                               std::span<double>(stress_scratch_.data(), n * fe::kStressValues));
            for (std::size_t e = 0; e < n; ++e) {
                const double* r = stress_scratch_.data() + e * fe::kStressValues;
                for (int k = 0; k < 6; ++k) fields_[sb.stress + 6 * e + k] = r[k];
                fields_[sb.von_mises + e] = fe::von_mises(r);
                if (sb.bottom != npos)
                    for (int k = 0; k < 6; ++k) {
                        fields_[sb.bottom + 6 * e + k] = r[6 + k];
                        fields_[sb.top + 6 * e + k] = r[12 + k];
                    }
                if (sb.von_mises_max != npos)
                    fields_[sb.von_mises_max + e] = std::max(fe::von_mises(r + 6), fe::von_mises(r + 12));
                if (sb.plastic != npos) fields_[sb.plastic + e] = r[18];
            }
        }
        writer_.append_kinematics(state.time, positions_, quaternions_, fe_->x, fields_);
    } else {
        writer_.append_kinematics(state.time, positions_, quaternions_, {}, fields_);
    }
}

}  // namespace occ::solver
