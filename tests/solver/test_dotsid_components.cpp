// The DoTSID component tests of the thesis' test matrix (dotsid-data.md section 4, decks in
// decks/components/, docs/drafts/components.md): the damper unit struck along its axis (test
// 05, damper_31/45/65.xml) and the thorax on its brackets struck by the 20.75 kg guided impactor
// (test 10, thorax_41/83.xml). What is checked must hold whatever the calibration: momentum
// against the contact's (and the damper's) impulse, the energy balance, a rebound slower than
// the impact, the stroke and peak loads rising with the speed, contact onsets from the gap and
// the speed, and for the damper an independent one-mass integration of its own characteristic.
// CTest runs each TEST in a process of its own, so each TEST runs its deck's speeds once and
// makes every check on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/model/compile.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

namespace fs = std::filesystem;
using namespace occ;
using occ::solver::testing::max_abs;
using occ::solver::testing::onset;
using occ::solver::testing::trapezoid;

namespace {

const std::string kComponents = std::string(OCC_SOURCE_DIR) + "/decks/components/";

// One speed of a component deck, run to its TIME_END.
struct SpeedRun {
    double speed = 0;
    solver::Model model;
    solver::RunResult result;
    std::unique_ptr<output::RunFile> file;
    std::vector<double> t;
    std::vector<double> y(const std::string& output, const std::string& component) const {
        return file->component(output, component);
    }
    ~SpeedRun() {
        if (!file) return;
        const std::string path = file->path();
        file.reset();
        fs::remove(path);
    }
};

std::unique_ptr<SpeedRun> run_speed(const std::string& deck, double speed) {
    auto r = std::make_unique<SpeedRun>();
    r->speed = speed;
    const std::string path = kComponents + deck;
    parser::Deck d = parser::read_deck(path);
    parser::DeckIndex ix(d);
    r->model = solver::compile(ix);
    auto res = solver::testing::run(r->model, fs::path(deck).stem().string());
    r->result = res.result;
    r->file = std::make_unique<output::RunFile>(std::move(res.file));
    r->t = r->file->time();
    return r;
}

double body_mass(const solver::Model& m, const std::string& name) {
    for (const auto& b : m.bodies)
        if (b.name == name) return b.mass;
    ADD_FAILURE() << "no body " << name;
    return 0;
}

// What every impact must obey (the impactor's speed along y: -speed at the start):
// - its momentum change is the contact's impulse (OUTPUT_CONTACT: the force on the struck side;
//   the impactor feels the opposite), by the trapezoidal rule over the samples, to `momentum_tol`;
// - the energy balance closes within 0.5 % of the impact energy;
// - it leaves slower than it came (the damper and the foams dissipate; nothing drives it back);
// - its contact starts when the face has crossed the gap at the impact speed: at gap / speed, to
//   the first output sample after it.
void impact_checks(const SpeedRun& r, double mass, double gap, double momentum_tol, const std::string& test) {
    SCOPED_TRACE(std::to_string(r.speed) + " m/s");
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const std::string at = " at " + std::to_string(r.speed).substr(0, 3) + " m/s";
    const std::vector<double> v = r.y("Impactor_vel", "Y"), F = r.y("Face_force", "Y");
    ASSERT_NEAR(v.front(), -r.speed, 1e-12);
    const double dp = mass * (v.back() - v.front()), impulse = trapezoid(r.t, F);
    ASSERT_GT(dp, 0.5 * mass * r.speed);   // at least half the impact momentum taken
    const double err = std::abs(dp + impulse) / dp;
    occ_test::record(test, "impactor momentum change vs contact impulse" + at, err, momentum_tol, "relative");
    EXPECT_LT(err, momentum_tol) << "dp " << dp << " impulse " << impulse;

    const double E0 = 0.5 * mass * r.speed * r.speed;
    const double worst = max_abs(r.file->energy("balance_error"));
    occ_test::record(test, "energy balance error / impact energy" + at, worst / E0, 5e-3, "relative");
    EXPECT_LT(worst, 5e-3 * E0);

    occ_test::record(test, "rebound speed / impact speed" + at, v.back() / r.speed, 1.0, "-");
    EXPECT_GT(v.back(), 0.0) << "the impactor did not turn back";
    EXPECT_LT(v.back(), r.speed);

    const double dt_out = r.t[1] - r.t[0], expected = gap / r.speed;
    const double on = onset(r.t, r.y("Face_force", "RES"), 1.0);
    occ_test::record(test, "(contact onset - gap / speed) / output interval" + at, (on - expected) / dt_out, 1.0, "-");
    EXPECT_GE(on, expected - 1e-12);
    EXPECT_LE(on, expected + dt_out + 1e-12);
}

// Peaks of |x| of several runs rise with the speed (runs in increasing speed): the largest ratio
// of one run's peak to the next faster one's, below 1.
void rises_with_speed(const std::vector<std::unique_ptr<SpeedRun>>& runs, const std::string& output,
                      const std::string& component, const std::string& what, const std::string& test) {
    double worst = 0;
    for (std::size_t i = 1; i < runs.size(); ++i) {
        const double slow = max_abs(runs[i - 1]->y(output, component)), fast = max_abs(runs[i]->y(output, component));
        EXPECT_LT(slow, fast) << what << ": " << runs[i - 1]->speed << " m/s " << slow << ", " << runs[i]->speed << " m/s " << fast;
        worst = std::max(worst, slow / fast);
    }
    occ_test::record(test, what + ": peak at one speed / peak at the next faster", worst, 1.0, "-");
}

// ------------------------------------------------------------------------------ damper (05)

// The damper unit as one mass: impactor and rod end together on the Kelvin element's
// characteristic (read from the compiled model: its load function both sides of zero and its
// damping), from the speed they share after a perfectly plastic blow (momentum conserved:
// m_i v / (m_i + m_r)); RK4 at 1 us. Returns the largest compression (elongation < 0).
double one_mass_stroke(const solver::Model& m, double impactor, double rod, double speed) {
    const solver::Restraint* kel = nullptr;
    for (const auto& r : m.restraints)
        if (r.name == "/DoTSID/Damper_kel") kel = &r;
    EXPECT_TRUE(kel && kel->kind == solver::RestraintKind::Kelvin && kel->components.size() == 1);
    if (!kel) return 0;
    const solver::RestraintComponent& c = kel->components[0];
    const solver::Characteristic& ch = m.characteristics.at(static_cast<std::size_t>(c.characteristic));
    EXPECT_EQ(ch.hysteresis, solver::Hysteresis::None);
    // tension positive, resisting elongation x; side 1 of the load holds -f(-x) for x < 0
    auto force = [&](double x, double xd) {
        double f = x >= 0 ? ch.load[0](x) : -ch.load[1](-x);
        f += (ch.damp_coef + c.damp_coef) * xd;
        if (ch.damp_function >= 0) f += m.functions.at(static_cast<std::size_t>(ch.damp_function))(xd);
        return f;
    };
    const double mass = impactor + rod, h = 1e-6;
    double x = 0, xd = -impactor * speed / mass, lowest = 0;
    for (int i = 0; i < 200000 && xd < 0; ++i) {
        auto acc = [&](double px, double pv) { return -force(px, pv) / mass; };
        const double k1x = xd, k1v = acc(x, xd);
        const double k2x = xd + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
        const double k3x = xd + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
        const double k4x = xd + h * k3v, k4v = acc(x + h * k3x, xd + h * k3v);
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        lowest = std::min(lowest, x);
    }
    return lowest;
}

}  // namespace

// decks/components/damper_31.xml, damper_45.xml, damper_65.xml (about 1 s in all):
// - each impact as impact_checks, the momentum to 0.5 %: the outputs are sampled at every
//   10 us step, the blow's force spike lasts 0.15 to 0.3 ms (15 to 30 samples), and the
//   trapezoidal rule's error on a peak of width w sampled at h is about (pi h / w)^2 / 12 of it:
//   under 0.4 %;
// - impactor and rod end together lose exactly the Kelvin element's impulse (the translational
//   joint carries no load along its own axis), to 0.1 %: the damper force changes over the
//   millisecond of the blow, (pi 10 us / 1 ms)^2 / 12 = 1e-4, with margin;
// - the stroke agrees with one_mass_stroke to 2 %: the blow is not instantaneous (the rod end
//   runs ahead of the pair's common speed by up to a quarter for about a millisecond, some
//   3 mm of the 18 to 45 mm stroke, against a degressive damper), which moves the stroke by
//   about 1 % at most;
// - the stroke, the damper's peak force and the impactor's peak contact force rise with speed;
// - the damper's spherical mount does not turn: the blow is along its axis (1e-9 rad).
TEST(DotsidDamperComponent, ImpactsObeyMomentumEnergyAndTheOneMassDamper) {
    const std::string tn = occ_test::current_test();
    std::vector<std::unique_ptr<SpeedRun>> runs;
    runs.push_back(run_speed("damper_31.xml", 3.1));
    runs.push_back(run_speed("damper_45.xml", 4.5));
    runs.push_back(run_speed("damper_65.xml", 6.5));
    for (const auto& r : runs) ASSERT_TRUE(r->result.completed) << r->result.message;
    const double mi = body_mass(runs[0]->model, "/Impactor/Impactor_bod");
    const double mr = body_mass(runs[0]->model, "/DoTSID/DamperRod_bod");
    EXPECT_DOUBLE_EQ(mi, 4.7);
    for (const auto& r : runs) {
        const std::string at = " at " + std::to_string(r->speed).substr(0, 3) + " m/s";
        impact_checks(*r, mi, 0.001, 5e-3, tn);

        const std::vector<double> v = r->y("Impactor_vel", "Y"), vr = r->y("RodEnd_vel", "Y");
        const double dp = mi * (v.back() - v.front()) + mr * (vr.back() - vr.front());
        const double kel = trapezoid(r->t, r->y("Damper_force", "FORCE"));
        const double err = std::abs(dp + kel) / dp;
        occ_test::record(tn, "impactor + rod end momentum change vs damper impulse" + at, err, 1e-3, "relative");
        EXPECT_LT(err, 1e-3) << "dp " << dp << " damper impulse " << kel;

        const std::vector<double> stroke = r->y("Damper_stroke", "D1");
        const double lowest = *std::min_element(stroke.begin(), stroke.end());
        const double ref = one_mass_stroke(r->model, mi, mr, r->speed);
        ASSERT_LT(ref, 0.0);
        const double rel = std::abs(lowest - ref) / -ref;
        std::printf("damper %.1f m/s: stroke %.2f mm (one mass %.2f mm), damper peak %.0f N, impactor peak %.0f N\n", r->speed,
                    -lowest * 1e3, -ref * 1e3, max_abs(r->y("Damper_force", "FORCE")), max_abs(r->y("Face_force", "RES")));
        occ_test::record(tn, "stroke vs one-mass damper after a plastic blow" + at, rel, 0.02, "relative");
        EXPECT_LT(rel, 0.02) << "stroke " << lowest << " one mass " << ref;

        double turn = 0;
        for (const char* c : {"R1", "R2", "R3"}) turn = std::max(turn, max_abs(r->y("Damper_mount", c)));
        occ_test::record(tn, "damper mount rotation under an axial blow, rad" + at, turn, 1e-9, "rad");
        EXPECT_LT(turn, 1e-9);
    }
    rises_with_speed(runs, "Damper_stroke", "D1", "damper stroke", tn);
    rises_with_speed(runs, "Damper_force", "FORCE", "damper peak force", tn);
    rises_with_speed(runs, "Face_force", "RES", "impactor peak contact force", tn);
}

// decks/components/thorax_41.xml (60 ms) and thorax_83.xml (40 ms), about 40 s of CPU:
// - each impact as impact_checks, the momentum to 1 %: the outputs every 0.1 ms, the sharpest
//   load peak (the pads bottoming out) about 1 ms wide: (pi 0.1 / 1)^2 / 12 = 0.8 %;
// - the contact gives back no more than it took: its energy at the end (stored plus
//   dissipated) is not below -0.5 % of the impact energy (the element penalty, which follows
//   the densifying pads' modulus, ended at -17 % and -31 %: the deck's characteristic);
// - the face never passes the rib band: its travel, less the gap and the damper's stroke (the
//   pads' outer face moves with the clevis, on the damper axis where the face is aimed), is the
//   pads' crush, at most their 25 mm;
// - the blow, centred between the rib accelerometers on a rib cage symmetric about the damper
//   axis, gives the upper and lower rib the same lateral acceleration (to 1e-5 of its peak);
// - the damper stroke and the impactor's peak contact force rise with speed.
TEST(DotsidThoraxComponent, ImpactsObeyMomentumEnergyAndTheRibCagesGeometry) {
    const std::string tn = occ_test::current_test();
    std::vector<std::unique_ptr<SpeedRun>> runs;
    runs.push_back(run_speed("thorax_41.xml", 4.1));
    runs.push_back(run_speed("thorax_83.xml", 8.3));
    for (const auto& r : runs) ASSERT_TRUE(r->result.completed) << r->result.message;
    const double mi = body_mass(runs[0]->model, "/Impactor/Impactor_bod");
    EXPECT_DOUBLE_EQ(mi, 20.75);
    const double gap = 0.002, pad = 0.025;
    for (const auto& r : runs) {
        const std::string at = " at " + std::to_string(r->speed).substr(0, 3) + " m/s";
        impact_checks(*r, mi, gap, 1e-2, tn);

        const double E0 = 0.5 * mi * r->speed * r->speed;
        const std::vector<double> contact = r->file->energy("contact");
        occ_test::record(tn, "-(contact energy at the end) / impact energy" + at, -contact.back() / E0, 5e-3, "relative");
        EXPECT_GT(contact.back(), -5e-3 * E0);

        const std::vector<double> v = r->y("Impactor_vel", "Y"), stroke = r->y("Damper_stroke", "D1");
        double travel = 0, crush = 0;
        for (std::size_t i = 1; i < r->t.size(); ++i) {
            travel += 0.5 * (r->t[i] - r->t[i - 1]) * (v[i] + v[i - 1]);
            crush = std::max(crush, stroke[i] - travel - gap);
        }
        std::printf("thorax %.1f m/s: stroke %.2f mm, pad crush %.2f mm, impactor peak %.0f N, ribs %.0f m/s^2 (unfiltered)\n",
                    r->speed, -*std::min_element(stroke.begin(), stroke.end()) * 1e3, crush * 1e3,
                    max_abs(r->y("Face_force", "RES")), max_abs(r->y("Rib_up_acc", "Y")));
        occ_test::record(tn, "largest pad crush (face travel - gap - damper stroke), m" + at, crush, pad, "m");
        EXPECT_GT(crush, 0.0);
        EXPECT_LT(crush, pad);

        const std::vector<double> up = r->y("Rib_up_acc", "Y"), low = r->y("Rib_low_acc", "Y");
        double diff = 0;
        for (std::size_t i = 0; i < up.size(); ++i) diff = std::max(diff, std::abs(up[i] - low[i]));
        const double asym = diff / max_abs(up);
        occ_test::record(tn, "|upper - lower rib acceleration| / peak, centred blow" + at, asym, 1e-5, "relative");
        EXPECT_LT(asym, 1e-5);
    }
    rises_with_speed(runs, "Damper_stroke", "D1", "damper stroke", tn);
    rises_with_speed(runs, "Face_force", "RES", "impactor peak contact force", tn);
}
