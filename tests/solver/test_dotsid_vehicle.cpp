// The vehicle applications (decks/vehicle/, thesis chapter 5; docs/dotsid.md section 16): what
// must hold whatever the calibration of the simplified vehicle. FMVSS 201: the pole's impulse
// is the momentum the vehicle, its door and the dummy gain (the run is in the frame of the
// vehicle's initial motion, where the pole comes at it); FMVSS 214: the barrier's momentum is
// shared between it, the vehicle, the door and the dummy, nothing from outside. In both the
// energy balance closes, the door meets the pelvis (armrest) and the arm foam (trim) when its
// travel has closed the gaps the geometry gives, the events come in the order the geometry
// says, and the dummy ends no faster than the door that pushed it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "analysis/criteria.hpp"
#include "analysis/filters.hpp"
#include "output/h5_reader.hpp"
#include "solver/deck_run_file.hpp"
#include "solver/test_deck_util.hpp"
#include "output/h5_writer.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"
#include "support/verification.hpp"

namespace fs = std::filesystem;
using namespace occ;

namespace {

const std::string kDecks = std::string(OCC_SOURCE_DIR) + "/decks/vehicle/";

struct VehicleRun {
    std::string label;
    std::shared_ptr<void> cleanup;   // removes the run's file once the reader below has closed it
    solver::Model model;
    solver::RunResult result;
    std::unique_ptr<output::RunFile> file;
    double body_mass = 0, door_mass = 0, armrest_mass = 0, striker_mass = 0;   // door, armrest: body and FE model
};

double body_mass(const solver::Model& m, const std::string& name) {
    for (const auto& b : m.bodies)
        if (b.name == name) return b.mass;
    ADD_FAILURE() << "no body " << name;
    return 0;
}

// The mass of an FE model's nodes (lumped, supported or free).
double fe_model_mass(const solver::Model& m, const std::string& name) {
    int index = -1;
    for (std::size_t i = 0; i < m.fe.models.size(); ++i)
        if (m.fe.models[i].name == name) index = static_cast<int>(i);
    EXPECT_GE(index, 0) << "no FE model " << name;
    double mass = 0;
    for (std::size_t n = 0; n < m.fe.node_model.size(); ++n)
        if (m.fe.node_model[n] == index) mass += m.fe.mass[n];
    return mass;
}

VehicleRun run(const std::string& deck_file, const std::string& label, double end, const std::string& striker) {
    VehicleRun r;
    r.label = label;
    parser::Deck deck = parser::read_deck(kDecks + deck_file);
    {
        parser::DeckIndex ix(deck);
        r.model = solver::compile(ix);
    }
    // Outputs at every multibody step: the momentum checks integrate the contact and crush
    // forces with the trapezoidal rule.
    r.model.control.output_step = r.model.control.time_step;
    r.body_mass = body_mass(r.model, "/Vehicle/Vehicle_bod");
    r.door_mass = body_mass(r.model, "/Vehicle/Door_bod") + fe_model_mass(r.model, "/Vehicle/Door_fem");
    r.armrest_mass = body_mass(r.model, "/Vehicle/Armrest_bod") + fe_model_mass(r.model, "/Vehicle/Armrest_fem");
    r.striker_mass = body_mass(r.model, striker);
    occ_test::DeckRunFile f = occ_test::run_deck_to_file(r.model, kDecks + deck_file, "vehicle", label, end);
    r.result = f.result;
    r.file = std::move(f.file);
    r.cleanup = f.cleanup;
    return r;
}

double integral(const std::vector<double>& t, const std::vector<double>& f) {
    double s = 0;
    for (std::size_t i = 1; i < t.size(); ++i) s += 0.5 * (t[i] - t[i - 1]) * (f[i] + f[i - 1]);
    return s;
}

// The lateral impulse the dummy took from everything outside it: the door's trim and armrest,
// the seat and seat back (OUTPUT_CONTACT: the force on the dummy's nodes), and the pole on the
// head where there is one. Gravity is vertical.
double dummy_impulse(const VehicleRun& r) {
    const std::vector<double> t = r.file->time();
    double p = 0;
    for (const char* c : {"DoorArm_load", "DoorPelvis_load", "Seat_load", "SeatBack_load"}) p += integral(t, r.file->component(c, "Y"));
    if (r.file->exists("/time_history/PoleHead_load")) p += integral(t, r.file->component("PoleHead_load", "Y"));
    return p;
}

using occ::solver::testing::onset_index;
using occ::solver::testing::face_y;

const std::string kArmFoam = "/DoTSID/ArmFoam_L_fem/ArmFoam_prt", kPelvisSkin = "/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt",
                  kTrim = "/Vehicle/Door_fem/DoorTrim_prt", kArmrest = "/Vehicle/Armrest_fem/ArmrestFace_prt";

// The momentum of the vehicle's rigid parts gained since the start, along y: the body, the door
// (with its FE trim, counted at the door's speed: its crushed face moves otherwise, by less than
// 0.1 % of the total) and the armrest (with its face).
double vehicle_momentum_gain(const VehicleRun& r) {
    auto gain = [&](const char* vel, double m) {
        const std::vector<double> v = r.file->component(vel, "Y");
        return m * (v.back() - v.front());
    };
    return gain("Vehicle_vel", r.body_mass) + gain("Door_vel", r.door_mass) + gain("Armrest_vel", r.armrest_mass);
}

// Energy: the balance error within 0.5 % of the work done on the model from outside (the pole's
// prescribed motion) or of the barrier's kinetic energy, as the EBS and LGI decks' (the
// coupling's one-step lag and the contacts' order-h work); no contact gives back more than it
// took (contact energy never below -0.1 % of it).
void balances_its_energy(const VehicleRun& r, const std::string& test, double scale) {
    const std::vector<double> bal = r.file->energy("balance_error"), contact = r.file->energy("contact");
    double worst = 0, least = 0;
    for (double b : bal) worst = std::max(worst, std::abs(b));
    for (double c : contact) least = std::min(least, c);
    std::printf("%s: energy balance error %.2f J, least contact energy %.3f J, of %.0f J\n", r.label.c_str(), worst, least, scale);
    occ_test::record(test, r.label + ": energy balance error / the impact's energy", worst / scale, 5e-3, "relative");
    occ_test::record(test, r.label + ": -(least contact energy) / the impact's energy", -least / scale, 1e-3, "relative");
    EXPECT_LT(worst, 5e-3 * scale) << r.label;
    EXPECT_GT(least, -1e-3 * scale) << r.label;
}

// The door's travel inwards (-y) relative to a point of the dummy closes the gap between the
// door part's face and the dummy part's face at the onset of their contact: by the sample where
// the load starts and not before the one ahead of it, to within 2 mm (the EBS decks' tolerance).
// The travel is the rigid body's that carries the face (the integral of its speed): the
// armrest's face is rigid on its body; the trim's is free FE nodes 30 mm ahead of the supported
// inner panel, and under the door's acceleration (about 2000 m/s^2 as the pole or barrier takes
// it up) its 30 mm of foam at 100 kg/m^3 carry rho L a = 6 kPa at their root: its face lags the
// panel by 0.2 mm (E 0.8 MPa); the 1 N threshold may see a touch one sample (10 us: 0.1 mm)
// late, and the dummy's face deforms before the door arrives when the door loads it elsewhere
// (the arm foam as the pelvis is pushed: the EBS decks measured 0.9 mm).
struct Strike {
    std::string load, velocity, door_part, dummy_part, dummy_point;
};
std::vector<double> door_strikes(const VehicleRun& r, const std::string& test, const std::vector<Strike>& strikes) {
    const std::vector<double> t = r.file->time();
    std::vector<double> times;
    for (const Strike& s : strikes) {
        const std::vector<double> v = r.file->component(s.velocity, "Y");
        std::vector<double> travel(t.size(), 0.0);
        for (std::size_t i = 1; i < t.size(); ++i) travel[i] = travel[i - 1] - 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
        const double gap = face_y(r.model, s.door_part, false) - face_y(r.model, s.dummy_part, true);
        EXPECT_GT(gap, 0.05) << r.label << " " << s.load;
        const std::size_t i = onset_index(r.file->component(s.load, "RES"), 1.0);
        EXPECT_LT(i, t.size()) << r.label << ": " << s.load << " never starts (gap " << gap << " m)";
        if (i == 0 || i >= t.size()) {
            times.push_back(1e9);
            continue;
        }
        const std::vector<double> y = r.file->component(s.dummy_point, "Y");
        auto closing = [&](std::size_t j) { return travel[j] + (y[j] - y.front()); };
        const double miss = std::max({0.0, gap - closing(i), closing(i - 1) - gap});
        std::printf("%s: %s starts at %.2f ms, gap %.1f mm, closed %.2f / %.2f mm at the samples around; the door at %.2f m/s\n",
                    r.label.c_str(), s.load.c_str(), t[i] * 1e3, gap * 1e3, closing(i - 1) * 1e3, closing(i) * 1e3, -v[i]);
        occ_test::record(test, r.label + ": " + s.load + " onset, gap left unexplained by the door's travel, m", miss, 2e-3, "m");
        EXPECT_LT(miss, 2e-3) << r.label << ": " << s.load << " at " << t[i] << " s, gap " << gap;
        times.push_back(t[i]);
    }
    return times;
}

// A FIR100-filtered lateral acceleration in g, and the time it first exceeds `level`, its peak's.
struct Filtered {
    double peak = 0, peak_time = 0, first_above = 1e9;
};
Filtered filtered(const output::RunFile& f, const char* name, double level) {
    const std::vector<double> t = f.time();
    const std::vector<double> g = analysis::to_g(f.component(name, "Y"));
    const analysis::Signal s = analysis::fir100(analysis::SignalView{t.front(), t[1] - t[0], g});
    Filtered out;
    for (std::size_t i = 0; i < s.y.size(); ++i) {
        const double ti = s.t0 + s.dt * static_cast<double>(i);
        if (std::abs(s.y[i]) > out.peak) out.peak = std::abs(s.y[i]), out.peak_time = ti;
        if (out.first_above > 1e8 && std::abs(s.y[i]) > level) out.first_above = ti;
    }
    return out;
}

// The order the geometry gives: the armrest (80 mm from the pelvis) before the trim (120 mm from
// the arm foam); the pelvis' and the ribs' accelerations rise (20 g, FIR100) and peak only after
// the door meets them, each allowed the FIR100's reach ahead of an event (its half-length, 27
// samples at 1600 Hz: 16.9 ms, would let a filtered signal rise before its cause; the 20 g level
// is one the unfiltered signal crosses no earlier than 1 ms after contact, measured).
void events_in_order(const VehicleRun& r, const std::string& test, double pelvis_onset, double arm_onset) {
    EXPECT_LT(pelvis_onset, arm_onset) << r.label << ": the armrest is nearer the pelvis than the trim the arm foam";
    const Filtered pel = filtered(*r.file, "Pelvis_acc", 20), up = filtered(*r.file, "Rib_up_acc", 20),
                   low = filtered(*r.file, "Rib_low_acc", 20);
    std::printf("%s: pelvis %.1f g at %.2f ms (20 g at %.2f ms), upper rib %.1f g at %.2f ms, lower rib %.1f g at %.2f ms\n",
                r.label.c_str(), pel.peak, pel.peak_time * 1e3, pel.first_above * 1e3, up.peak, up.peak_time * 1e3, low.peak,
                low.peak_time * 1e3);
    EXPECT_GT(pel.peak_time, pelvis_onset) << r.label;
    EXPECT_GT(std::max(up.peak_time, low.peak_time), arm_onset) << r.label;
    EXPECT_GT(pel.first_above, pelvis_onset - 0.0169) << r.label;
    occ_test::record(test, r.label + ": the armrest's onset less the pelvis peak's time, s", pelvis_onset - pel.peak_time, 0, "s");
    occ_test::record(test, r.label + ": the trim's onset less the rib peak's time, s", arm_onset - std::max(up.peak_time, low.peak_time), 0, "s");
}

// The dummy's speed at the end: its mean lateral speed (its impulse over its mass) lies between
// none and the fastest the door went: foam contacts with plastic unloading (HYS_MODEL 2) give
// back little of what they store, so the door cannot throw the dummy faster than it went itself.
void dummy_no_faster_than_the_door(const VehicleRun& r, const std::string& test) {
    const double m = 83.155, v_mean = -dummy_impulse(r) / m;   // along -y: positive
    double door_max = 0;
    for (double v : r.file->component("Door_vel", "Y")) door_max = std::max(door_max, -v);
    std::printf("%s: the dummy's mean speed %.3f m/s inwards, the door's fastest %.3f m/s\n", r.label.c_str(), v_mean, door_max);
    occ_test::record(test, r.label + ": dummy's mean speed / the door's fastest", v_mean / door_max, 1.0, "-");
    EXPECT_GT(v_mean, 0.0) << r.label;
    EXPECT_LT(v_mean, door_max) << r.label;
}

// What the door does to the dummy, in either case: the armrest on the pelvis and the trim on the
// arm foam when the gaps close, the events in the geometry's order, the dummy no faster than the door.
void the_door_strikes_the_dummy(const VehicleRun& r, const std::string& test) {
    const std::vector<double> times = door_strikes(r, test,
                                                   {{"DoorPelvis_load", "Armrest_vel", kArmrest, kPelvisSkin, "PelvisSide_pos"},
                                                    {"DoorArm_load", "Door_vel", kTrim, kArmFoam, "ArmFoamFace_pos"}});
    ASSERT_EQ(times.size(), 2u);
    events_in_order(r, test, times[0], times[1]);
    dummy_no_faster_than_the_door(r, test);
}

}  // namespace

// FMVSS 201 to kEnd201: the vehicle at 29 km/h into the pole, in the frame of its initial
// motion (the pole at 8.06 m/s along -y, prescribed). Momentum: the pole's forces on the
// vehicle (the side structure's crush, a Kelvin element) and on the door and the head (the
// cylinder's contacts) over the run are the momentum the vehicle body, the door (its body and
// its FE trim), the armrest and the dummy (its contacts' impulse) gained, to 1 % (the trim's
// crushed face, counted at the door's speed, and the trapezoidal rule over 10 us samples: well
// under it; the dummy's share is about 15 %, the door's and armrest's about 10 %). Energy
// against the pole's work.
TEST(DotsidVehicle, Fmvss201PoleMomentumEnergyOnsetsAndOrder) {
    constexpr double kEnd201 = 0.025;   // s: the armrest at 14.7 ms, the trim at 19.2 ms, the pelvis peak at 20 ms
    const std::string test = occ_test::current_test();
    const VehicleRun r = run("fmvss201.xml", "FMVSS 201", kEnd201, "/Pole/Pole_bod");
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const std::vector<double> t = r.file->time();
    const std::vector<double> vp = r.file->component("Pole_vel", "Y");
    EXPECT_NEAR(vp.front(), -29 / 3.6, 1e-9);
    EXPECT_NEAR(vp.back(), -29 / 3.6, 1e-9);
    // the Kelvin's force (tension positive) acts on the vehicle's point along the line to the
    // pole, +y; the contacts' outputs are the force on their slave (the door, the head)
    const double pole = integral(t, r.file->component("SideCrush_force", "FORCE")) + integral(t, r.file->component("PoleDoor_load", "Y")) +
                        integral(t, r.file->component("PoleHead_load", "Y"));
    const double gained = vehicle_momentum_gain(r) + dummy_impulse(r);
    ASSERT_LT(pole, -1000.0);
    const double err = std::abs(gained - pole) / std::abs(pole);
    std::printf("FMVSS 201: pole impulse %.2f N s, momentum gained %.2f N s (vehicle's parts %.2f, dummy %.2f)\n", pole, gained,
                vehicle_momentum_gain(r), dummy_impulse(r));
    occ_test::record(test, "FMVSS 201: momentum gained vs the pole's impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01);
    // the pole's work: the force it feels times its (prescribed) speed
    const std::vector<double> kel = r.file->component("SideCrush_force", "FORCE"), door = r.file->component("PoleDoor_load", "Y"),
                              head = r.file->component("PoleHead_load", "Y");
    std::vector<double> power(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) power[i] = (kel[i] + door[i] + head[i]) * vp[i];
    const double work = integral(t, power);
    ASSERT_GT(work, 1000.0);
    balances_its_energy(r, test, work);
    the_door_strikes_the_dummy(r, test);
}

// FMVSS 214 to kEnd214: the barrier into the stationary vehicle. Momentum: nothing outside acts
// along y (the rails are frictionless, gravity vertical), so the barrier's loss is the vehicle
// body's, the door's and the dummy's gain, to 1 %. Energy against the barrier's kinetic energy.
// The barrier ends no slower than the vehicle body (they are still closing, or crushed together)
// and no slower than their common speed M v0 / (M + m) of a plastic impact with the whole vehicle.
TEST(DotsidVehicle, Fmvss214BarrierMomentumEnergyOnsetsAndOrder) {
    constexpr double kEnd214 = 0.025;   // s: the armrest at 16.1 ms, the trim at 19.3 ms
    const std::string test = occ_test::current_test();
    const VehicleRun r = run("fmvss214.xml", "FMVSS 214", kEnd214, "/MDB/MDB_bod");
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const std::vector<double> vm = r.file->component("MDB_vel", "Y"), vv = r.file->component("Vehicle_vel", "Y");
    const double v0 = -vm.front();
    EXPECT_NEAR(v0, 54 / 3.6 * std::cos(27 * M_PI / 180), 1e-9);
    const double lost = r.striker_mass * (vm.back() - vm.front());   // > 0: slowing along -y
    const double gained = -(vehicle_momentum_gain(r) + dummy_impulse(r));
    ASSERT_GT(lost, 1000.0);
    const double err = std::abs(gained - lost) / lost;
    std::printf("FMVSS 214: barrier lost %.2f N s, gained %.2f N s (dummy %.2f)\n", lost, gained, -dummy_impulse(r));
    occ_test::record(test, "FMVSS 214: momentum the vehicle, door and dummy gained vs the barrier's loss", err, 0.01, "relative");
    EXPECT_LT(err, 0.01);
    balances_its_energy(r, test, 0.5 * r.striker_mass * v0 * v0);
    const double total = r.striker_mass + r.body_mass + r.door_mass + r.armrest_mass + 83.155, common = r.striker_mass * v0 / total;
    std::printf("FMVSS 214: barrier %.3f m/s, vehicle %.3f m/s at the end; common speed %.3f m/s\n", -vm.back(), -vv.back(), common);
    EXPECT_GE(-vm.back(), -vv.back() - 1e-6);
    EXPECT_GE(-vm.back(), common - 1e-6);
    the_door_strikes_the_dummy(r, test);
}
