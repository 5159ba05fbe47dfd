#pragma once
// The Recorder: turns the Model's outputs into /time_history channels, samples them from
// the State at the output interval and streams them to the run file (design.md).
#include <string>
#include <vector>

#include "output/h5_writer.hpp"
#include "solver/contact/contact.hpp"
#include "solver/fe/fe.hpp"
#include "solver/mb/mb_state.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/model.hpp"

namespace occ::solver {

class Recorder {
public:
    // Declares every channel, the energies and the kinematics on `writer` (before start).
    Recorder(const Model& model, output::RunWriter& writer, std::size_t expected_samples);

    // Called once before the first step: remembers initial positions (LIN_DISP) and energy.
    // `restraints`: the run's restraint state (OUTPUT_RESTRAINT, restraint energies), or
    // nullptr for a model without restraints; the same at every call.
    void begin(const mb::MbState& state, const mb::RestraintState* restraints = nullptr);
    void sample_time_history(const mb::MbState& state, const mb::RestraintState* restraints = nullptr);
    void sample_kinematics(const mb::MbState& state);
    // The run's FE state (node coordinates, FE energies); before begin(), the same until the end.
    void attach_fe(const fe::FeState* fe) { fe_ = fe; }
    // The run's contact state (OUTPUT_CONTACT, the contact energy); before begin().
    void attach_contacts(const contact::ContactState* cs) { contacts_ = cs; }

    // Recorded values of one output component kept in memory (those the deck's INJURY
    // criteria read), and the sample times. Throws std::out_of_range for one not kept.
    const std::vector<double>& kept(const std::string& output, const std::string& component) const;
    const std::vector<double>& times() const { return times_; }

    // Energy kinds: kinetic, internal, hourglass, contact, external_work, total, potential,
    // balance_error (total - external_work - its initial value), restraint_elastic,
    // restraint_hysteresis, restraint_damping (internal = their sum, until FE adds its own).
    // external_work excludes the restraints' work (they are internal).
    static constexpr int kEnergyKinds = 11;

private:
    void fill_energy(const mb::MbState& state, const mb::RestraintState* restraints);

    const Model& model_;
    output::RunWriter& writer_;
    const fe::FeState* fe_ = nullptr;
    const contact::ContactState* contacts_ = nullptr;
    std::vector<double> row_, energy_, positions_, quaternions_;
    // OUTPUT_FE ELEMENT_STRESS=ON: per written block, where its elements' values go in the
    // kinematics field row (offsets of its first element; npos: the dataset is not written).
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
    struct StressBlock {
        int block = -1;
        std::size_t stress = 0, von_mises = 0, bottom = npos, top = npos, von_mises_max = npos, plastic = npos;
    };
    std::vector<StressBlock> stress_blocks_;
    std::vector<double> fields_;          // the kinematics field row (NaN where no element is written)
    std::vector<double> stress_scratch_;  // kStressValues per element of the largest written block
    void declare_element_stress();
    std::vector<Vec3> initial_point_;
    std::vector<Vec3> initial_rel_;                      // OUTPUT_BODY_REL positions at the start (LIN_DISP)
    std::vector<std::vector<int>> restraint_columns_;   // per OUTPUT_RESTRAINT: the Dof indices (KELVIN: {0})
    double initial_balance_ = 0;
    struct Kept {
        std::string output, component;
        std::size_t column;
        std::vector<double> values;
    };
    std::vector<Kept> kept_;
    std::vector<double> times_;
};

// Unit and components of a body signal (as written in /time_history attributes).
const char* body_signal_unit(BodySignal s);
const char* body_signal_name(BodySignal s);

}  // namespace occ::solver
