#include <algorithm>
#include "solver/simulation.hpp"

#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/injury.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/recorder.hpp"

namespace occ::solver {

namespace {

std::string fe_failure(const Model& model, const fe::FeState& fe) {
    std::string what = "t = " + std::to_string(fe.time) + " s: ";
    if (fe.failed_block >= 0 && fe.failed_element >= 0) {
        const fe::ElementBlock& b = model.fe.blocks[static_cast<std::size_t>(fe.failed_block)];
        const fe::Part& p = model.fe.parts[static_cast<std::size_t>(b.part)];
        const parser::SourceLoc row{b.loc.file, b.rows[static_cast<std::size_t>(fe.failed_element)]};
        what += "element " + std::to_string(b.ids[static_cast<std::size_t>(fe.failed_element)]) + " of PART \"" + p.name +
                "\" (" + fe::formulation_name(b.formulation) + ", " + model.where(row) + ") ";
    } else if (fe.failed_rigid >= 0) {
        const fe::RigidElement& r = model.fe.rigid_elements[static_cast<std::size_t>(fe.failed_rigid)];
        what += "RIGID_ELEMENT \"" + r.name + "\" (" + model.where(r.loc) + ") ";
    } else if (fe.failed_node >= 0) {
        what += "node " + std::to_string(model.fe.node_ids[static_cast<std::size_t>(fe.failed_node)]) + " ";
    }
    return what + fe.failure;
}

// Steps between samples for an output interval (at least one step).
std::int64_t every(double interval, double dt) {
    return std::max<std::int64_t>(1, std::llround(interval / dt));
}

}  // namespace

RunResult simulate(const Model& model, output::RunWriter& writer, const RunOptions& options) {
    using clock = std::chrono::steady_clock;
    auto t_wall = clock::now();
    RunResult result;
    const Control& c = model.control;
    double t_end = options.end_time > 0 ? std::min(options.end_time, c.time_end) : c.time_end;
    const double dt = c.time_step;
    const std::int64_t n_steps = std::max<std::int64_t>(1, std::llround(std::ceil((t_end - c.time_start) / dt - 1e-9)));
    const std::int64_t th_every = every(c.output_step, dt), ani_every = every(c.output_step_ani, dt);
    const std::size_t expected = static_cast<std::size_t>(n_steps / th_every + 1);

    Recorder recorder(model, writer, expected);
    mb::MbState state;
    mb::RestraintState restraints;
    contact::ContactState contacts;
    fe::FeState fe_state;
    Coupling coupling;
    const bool has_fe = !model.fe.empty();
    output::RunStats stats;
    stats.dt_min = stats.dt_max = dt;
    try {
        mb::init(model, state);
        mb::init_restraints(model, state, restraints);   // their loads through the kernel's hook
        contact::init_contacts(model, state, restraints, contacts);   // chains the restraints' hook
        recorder.attach_contacts(&contacts);
        state.outputs = mb::Outputs::Kinematics;   // accelerations evaluated only at output times
        if (has_fe) {
            fe_state.threads = options.threads;
            fe::init(model.fe, model.functions, fe_state);
            fe_state.time = c.time_start;
            init_coupling(model, state, fe_state, coupling, dt, &contacts);
            settle(model, state, fe_state, coupling, &contacts);   // INITIAL.FE_MODEL (none: nothing)
            recorder.attach_fe(&fe_state);
            stats.dt_min = dt / coupling.cycles;
            stats.dt_max = dt / *std::min_element(coupling.model_cycles.begin(), coupling.model_cycles.end());
        }
        recorder.begin(state, &restraints);
        recorder.sample_time_history(state, &restraints);
        recorder.sample_kinematics(state);
        auto last_progress = clock::now();
        for (std::int64_t i = 1; i <= n_steps; ++i) {
            double h = i == n_steps ? (t_end - c.time_start) - (n_steps - 1) * dt : dt;   // land on t_end
            mb::clear_loads(state);
            if (has_fe) apply_support_loads(model, state, coupling);
            contact::step_with_contacts(model, state, restraints, contacts, h);
            ++result.steps;
            if (has_fe && !state.failed) {
                const FeAdvance a = advance_fe(model, state, fe_state, coupling, h, &contacts);
                fe_state.time = state.time;   // no drift of the FE clock against the multibody one
                stats.dt_min = std::min(stats.dt_min, a.dt_min);
                stats.dt_max = std::max(stats.dt_max, a.dt_max);
                if (fe_state.failed) throw RunError(fe_failure(model, fe_state));
            }
            if (state.failed) {
                const Joint& j = model.joints[state.failed_joint];
                throw RunError("t = " + std::to_string(state.time) + " s: " + joint_type_keyword(j.type) + " \"" +
                               j.name + "\" (" + model.where(j.loc) +
                               "): the state became non-finite; the time step " + std::to_string(dt) +
                               " s is probably too long for the loads on this joint");
            }
            bool th = i % th_every == 0 || i == n_steps, ani = i % ani_every == 0 || i == n_steps;
            if (th || ani) mb::forward(model, state);
            if (th) recorder.sample_time_history(state, &restraints);
            if (ani) recorder.sample_kinematics(state);
            if (options.stop && options.stop->load(std::memory_order_relaxed))
                throw RunError("t = " + std::to_string(state.time) + " s: the run was interrupted");
            if (options.progress && (i & 255) == 0 && clock::now() - last_progress > std::chrono::milliseconds(200)) {
                last_progress = clock::now();
                options.progress(state.time, (state.time - c.time_start) / (t_end - c.time_start));
            }
        }
        evaluate_injuries(model, recorder, writer);
        result.completed = true;
    } catch (const RunError& e) {
        result.message = e.what();
    } catch (const UserError& e) {
        // A criterion that cannot be evaluated (a record too short for its filter) fails the run, saying why.
        result.message = e.what();
    }
    result.time_reached = state.time;
    result.wall_seconds = std::chrono::duration<double>(clock::now() - t_wall).count();
    stats.steps = result.steps;
    stats.wall_seconds = result.wall_seconds;
    if (result.completed) writer.complete(stats);
    else writer.fail(result.message, stats);
    return result;
}

}  // namespace occ::solver
