// The EBS rigid-impactor decks (decks/ebs/, thesis chapter 6, tests 17 to 20; docs/drafts/ebs.md):
// what must hold whatever the calibration. The impactor loses exactly its plates' contact
// impulse, the energy balance closes, each plate's load starts when the geometry (stagger, gap)
// and the speed say it must, and, the thesis' mass-sensitivity study (figure 6.1), the dummy's
// response changes little above 720 kg, by no more than the impactor's own speed change allows.
// Each run stops at 25 ms: the criteria peak by 16 ms, and the 25 ms hold the FIR100's reach
// beyond them.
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

const std::string kDecks = std::string(OCC_SOURCE_DIR) + "/decks/ebs/";
constexpr double kEnd = 0.025;   // s: the criteria's peaks are in by 16 ms (72 kg: the ribs at 15.7 ms)

// Sets VALUE of every DEFINE of `name`, in the deck and its includes (before the index evaluates them).
int set_define(parser::Record& r, const std::string& name, const std::string& value) {
    int n = 0;
    if (r.keyword == "DEFINE" && r.find("VAR_NAME") && *r.find("VAR_NAME") == name) r.set("VALUE", value), ++n;
    for (parser::Record& c : r.children) n += set_define(c, name, value);
    return n;
}

// One run of a deck to kEnd, the impactor's mass optionally changed (EBS_MASS), with the model
// kept for its geometry.
struct EbsRun {
    std::string label;
    std::shared_ptr<void> cleanup;   // removes the run's file once the reader below has closed it
    solver::Model model;
    solver::RunResult result;
    std::unique_ptr<output::RunFile> file;
    double mass = 0;    // the impactor's, from the compiled model
    double speed = 0;   // its initial speed
};

EbsRun run(const std::string& deck_file, const std::string& label, double mass = 0) {
    EbsRun r;
    r.label = label;
    parser::Deck deck = parser::read_deck(kDecks + deck_file);
    if (mass > 0) {
        EXPECT_GE(set_define(deck.root, "EBS_MASS", std::to_string(mass)), 1) << deck_file;
    }
    {
        parser::DeckIndex ix(deck);
        r.model = solver::compile(ix);
    }
    // Outputs at every multibody step: the momentum check integrates the contact forces, and the
    // deck's 0.1 ms would sample the first touch's two-cycle spike (the plates bringing the
    // surface nodes to their speed) as if it lasted 0.1 ms.
    r.model.control.output_step = r.model.control.time_step;
    for (const auto& b : r.model.bodies)
        if (b.name == "/EBS/Impactor_bod") r.mass = b.mass;
    occ_test::DeckRunFile f = occ_test::run_deck_to_file(r.model, kDecks + deck_file, "ebs", label, kEnd);
    r.result = f.result;
    r.file = std::move(f.file);
    r.cleanup = f.cleanup;
    r.speed = -r.file->component("Impactor_vel", "Y").front();
    return r;
}

// The plates' contact outputs: every OUTPUT_CONTACT whose name starts with a plate's.
std::vector<std::string> plate_contacts(const output::RunFile& f) {
    std::vector<std::string> names;
    for (const auto& th : f.time_histories())
        if (th.signal_type == "FORCE" && th.name.find("Plate_") != std::string::npos) names.push_back(th.name);
    return names;
}

using occ::solver::testing::onset_index;
using occ::solver::testing::face_y;
using occ::solver::testing::z_range;

// Momentum: the impactor (one rigid body on a frictionless rail, no gravity along it) loses
// exactly the impulse of its plates' contacts (OUTPUT_CONTACT: the force on the dummy's nodes;
// the impactor feels its opposite), to 1 % (the outputs sampled at every multibody step, the
// trapezoidal rule over them).
void impactor_loses_the_contacts_impulse(const EbsRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time(), v = r.file->component("Impactor_vel", "Y");
    double impulse = 0;
    for (const std::string& c : plate_contacts(*r.file)) {
        const std::vector<double> f = r.file->component(c, "Y");
        for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (t[i] - t[i - 1]) * (f[i] + f[i - 1]);
    }
    const double dp = r.mass * (v.back() - v.front());   // along y: v0 < 0, slowing: dp > 0
    ASSERT_GT(dp, 10.0) << r.label;
    const double err = std::abs(dp + impulse) / dp;
    occ_test::record(test, r.label + ": impactor momentum change vs its plates' contact impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << r.label << ": dp " << dp << " impulse " << impulse;
}

// Energy: the balance error stays within 0.5 % of the impact energy M v0^2 / 2 (the coupling's
// one-step lag and the contacts' order-h work), and, since a 720 kg impactor keeps most of its
// energy, also within 0.5 % of the work it did on the dummy (its kinetic energy lost by 25 ms):
// the errors scale with that work, not with the energy the impactor carries on.
void runs_and_balances_its_energy(const EbsRun& r, const std::string& test) {
    const std::vector<double> bal = r.file->energy("balance_error"), v = r.file->component("Impactor_vel", "Y");
    double worst = 0;
    for (double b : bal) worst = std::max(worst, std::abs(b));
    const double E0 = 0.5 * r.mass * r.speed * r.speed, W = E0 - 0.5 * r.mass * v.back() * v.back();
    occ_test::record(test, r.label + ": energy balance error / impact energy", worst / E0, 5e-3, "relative");
    occ_test::record(test, r.label + ": energy balance error / work on the dummy", worst / W, 5e-3, "relative");
    EXPECT_LT(worst, 5e-3 * E0) << r.label;
    EXPECT_LT(worst, 5e-3 * W) << r.label << ": work " << W << " J";
}

// A plate and what it strikes: its load output, its face, the struck part and the point of the
// struck part's body where the plate's centre meets it (an OUTPUT_BODY LIN_POS of ebs_common.xml).
struct Strike {
    std::string load, plate, target, body_pos;
};
const std::string kThoraxPlate = "/EBS/ThoraxPlate_fem/Face_prt", kAbdomenPlate = "/EBS/AbdomenPlate_fem/Face_prt",
                  kPelvisPlate = "/EBS/PelvisPlate_fem/Face_prt", kArmFoam = "/DoTSID/ArmFoam_L_fem/ArmFoam_prt",
                  kRibPads = "/DoTSID/RibPads_fem/RibPads_prt", kPelvisSkin = "/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt";

// Onsets from the geometry and the speed. The stagger first: the plates' faces lie ahead of the
// thorax plate's by the test's code XX/YY/ZZ (mm). Then each plate's load starts at the output
// sample where the gap between its face and the surface it strikes, both at their start, is
// closed: the impactor's travel (the integral of its speed) less the struck point's own lateral
// travel (a point of its body: the pelvis rolls and the thorax bends on the lumbar spine as they
// are pushed). It must have closed by that sample and not before the previous one, to within
// 2 mm (DotsidLgi's tolerance for its pelvis plate): the 1 N threshold may see a first touch one
// sample late (0.8 mm of travel at 8 m/s), and the FE face on the body deforms before its plate
// arrives when another plate loads it (measured: the pelvis skin 0.9 mm towards the pelvis plate
// after the abdomen plate's 6 ms on the pelvis' top edge, with the dummy 3 cm higher; 2 mm is 4 %
// of the flesh's 50 mm). A plate that strikes nothing (the abdomen plate: no abdomen yet)
// carries no load at all.
void contacts_start_when_the_geometry_closes(const EbsRun& r, const std::string& test, const std::vector<double>& stagger,
                                             const std::vector<Strike>& strikes, const std::vector<std::string>& idle) {
    const double yt = face_y(r.model, kThoraxPlate, false);
    const double ahead[3] = {0.0, yt - face_y(r.model, kAbdomenPlate, false), yt - face_y(r.model, kPelvisPlate, false)};
    for (int k = 0; k < 3; ++k) {
        const double err = std::abs(ahead[k] - (stagger[static_cast<std::size_t>(k)] - stagger[0]));
        occ_test::record(test, r.label + ": plate " + std::to_string(k) + " ahead of the thorax plate vs the stagger code, m", err, 1e-9, "m");
        EXPECT_LT(err, 1e-9) << r.label << " plate " << k;
    }
    const std::vector<double> t = r.file->time(), v = r.file->component("Impactor_vel", "Y");
    std::vector<double> travel(t.size(), 0.0);   // the impactor's, along -y
    for (std::size_t i = 1; i < t.size(); ++i) travel[i] = travel[i - 1] - 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
    for (const Strike& s : strikes) {
        const double gap = face_y(r.model, s.plate, false) - face_y(r.model, s.target, true);
        ASSERT_GT(gap, 0.0) << r.label << " " << s.load << " starts penetrating";
        // the first sample with a load: a contact's force is exactly zero before it touches, and
        // the first struck nodes bounce ahead of a plate (the penalty's restitution) for a few cycles
        const std::size_t i = onset_index(r.file->component(s.load, "RES"), 1.0, 1);
        ASSERT_LT(i, t.size()) << r.label << ": " << s.load << " never starts (gap " << gap << " m)";
        ASSERT_GT(i, 0u) << r.label << ": " << s.load;
        const std::vector<double> y = r.file->component(s.body_pos, "Y");
        auto closing = [&](std::size_t j) { return travel[j] + (y[j] - y.front()); };
        const double miss = std::max({0.0, gap - closing(i), closing(i - 1) - gap});
        std::printf("%s: %s starts at %.2f ms, gap %.2f mm at %.2f m/s (%.2f ms), closing %.2f / %.2f mm at the samples around\n",
                    r.label.c_str(), s.load.c_str(), t[i] * 1e3, gap * 1e3, r.speed, gap / r.speed * 1e3, closing(i - 1) * 1e3,
                    closing(i) * 1e3);
        occ_test::record(test, r.label + ": " + s.load + " onset, gap left unexplained by the travel, m", miss, 2e-3, "m");
        EXPECT_LT(miss, 2e-3) << r.label << ": " << s.load << " at " << t[i] << " s, gap " << gap;
    }
    for (const std::string& c : idle) {
        double worst = 0;
        for (double f : r.file->component(c, "RES")) worst = std::max(worst, std::abs(f));
        occ_test::record(test, r.label + ": " + c + " (strikes nothing), peak N", worst, 1.0, "N");
        EXPECT_LT(worst, 1.0) << r.label << ": " << c;
    }
}

// The criteria of the regulation from the run's lateral accelerations, FIR100 filtered as the
// solver's INJURY.* do, with the times of their peaks.
struct Criteria {
    double pelvis = 0, pelvis_time = 0, tti = 0, tti_time = 0;
};
Criteria criteria(const output::RunFile& f) {
    const std::vector<double> t = f.time();
    auto filtered = [&](const char* name) {
        const std::vector<double> g = analysis::to_g(f.component(name, "Y"));
        return analysis::fir100(analysis::SignalView{t.front(), t[1] - t[0], g});
    };
    const analysis::Signal up = filtered("Rib_up_acc"), low = filtered("Rib_low_acc"), t12 = filtered("T12_acc"),
                           pel = filtered("Pelvis_acc");
    const analysis::TtiResult tti = analysis::tti(up, low, t12);
    const analysis::Peak p = analysis::pelvis_peak(pel);
    return {p.value, p.time, tti.value, std::max(tti.rib.time, tti.lower_spine.time)};
}

}  // namespace

// Tests 17 and 20 of the thesis' chapter 6 (ebs_00_150_100.xml at 720 kg, with 1440 kg and
// 72 kg for figure 6.1) and the other decks' physics (ebs_00_150_100_high.xml, ebs_00_100_00.xml).
// One TEST per group of runs: CTest runs every TEST in a process of its own.
//
// The mass sensitivity, argued. A rigid impactor of mass M at v0 striking a dummy of effective
// mass m_eff loses dv = v0 m_eff / (M + m_eff) (both at one speed at the end; thesis 6.1.1): the
// heavier it is, the more it is a prescribed motion. Doubling M from 720 kg changes its speed
// history by eps(t) = |v_2M(t) - v_M(t)| / v0, about half the 720 kg impactor's relative speed
// loss. The dummy's response to that motion then changes by at most 2 eps relative: a peak
// response scales as v^a with a = 2 - (2 - q) / (n + 1) < 2 for a mass pushed through a
// stiffening contact F ~ x^n whose rate dependence is F ~ v^q (q < 2; m x'' = c x'^q x^n,
// scaled by x = L X, t = (L / v) T, gives L^(n+1) ~ v^(2-q) and F ~ v^2 / L); a plateau foam
// (n = 0, q = 0) gives a = 0, an elastic one (n = 1, q = 0) a = 1, and a -> 2 only as the foam
// densifies. So |c_2M / c_M - 1| <= 2 eps, with eps the largest speed difference over everything
// the filtered peak depends on: up to its time and the FIR100's half-length (27 samples at
// 1600 Hz, 17 ms) beyond it, which the 25 ms run covers. The premise is checked too: the
// impactor's speed loss at 1440 kg is the one m_eff / (M + m_eff) predicts from the 720 kg run's
// m_eff, to 2 eps (the force history differs by no more than the response). A 72 kg impactor
// (eps of 30 % and more) is no prescribed motion: its criteria change by far more.
TEST(DotsidEbs, MomentumEnergyOnsetsAndMassSensitivity_00_150_100) {
    const std::string test = occ_test::current_test();
    const EbsRun heavy = run("ebs_00_150_100.xml", "00/150/100 720 kg");
    const EbsRun double_mass = run("ebs_00_150_100.xml", "00/150/100 1440 kg", 1440);
    const EbsRun light = run("ebs_00_150_100.xml", "00/150/100 72 kg", 72);
    for (const EbsRun* r : {&heavy, &double_mass, &light}) {
        ASSERT_TRUE(r->result.completed) << r->label << ": " << r->result.message;
        SCOPED_TRACE(r->label);
        impactor_loses_the_contacts_impulse(*r, test);
        runs_and_balances_its_energy(*r, test);
    }
    EXPECT_NEAR(heavy.mass, 720, 1e-9);
    EXPECT_NEAR(double_mass.mass, 1440, 1e-9);
    EXPECT_NEAR(light.mass, 72, 1e-9);
    {
        SCOPED_TRACE("onsets");
        // 00/150/100: the pelvis plate (100 mm ahead) strikes first, 1.5 mm from the pelvis skin;
        // the thorax plate meets the arm foam 15 mm later; the abdomen plate passes between the
        // pelvis (its flesh ends 14 mm below the plate) and the arm foam (19 mm above it)
        contacts_start_when_the_geometry_closes(
            heavy, test, {0.0, 0.150, 0.100},
            {{"PelvisPlate_load", kPelvisPlate, kPelvisSkin, "PelvisSide_pos"}, {"ThoraxPlate_load", kThoraxPlate, kArmFoam, "ArmFoamFace_pos"}},
            {"AbdomenPlate_pelvis_load", "AbdomenPlate_arm_load"});
        const auto abdomen = z_range(heavy.model, kAbdomenPlate), pelvis = z_range(heavy.model, kPelvisSkin),
                   arm = z_range(heavy.model, kArmFoam);
        EXPECT_LT(pelvis.second, abdomen.first);
        EXPECT_GT(arm.first, abdomen.second);
    }
    SCOPED_TRACE("mass sensitivity");
    const std::vector<double> v1 = heavy.file->component("Impactor_vel", "Y"), v2 = double_mass.file->component("Impactor_vel", "Y"),
                              v3 = light.file->component("Impactor_vel", "Y");
    ASSERT_EQ(v1.size(), v2.size());
    ASSERT_EQ(v1.size(), v3.size());
    const double v0 = heavy.speed;
    double eps = 0, eps_light = 0;
    for (std::size_t i = 0; i < v1.size(); ++i)
        eps = std::max(eps, std::abs(v2[i] - v1[i]) / v0), eps_light = std::max(eps_light, std::abs(v3[i] - v1[i]) / v0);
    // the premise: dv = v0 m_eff / (M + m_eff), m_eff from the 720 kg run
    const double dv1 = v1.back() - v1.front(), dv2 = v2.back() - v2.front();   // > 0: slowing along -y
    const double m_eff = heavy.mass * dv1 / (v0 - dv1), predicted = v0 * m_eff / (double_mass.mass + m_eff);
    std::printf("speed loss by %.0f ms: 720 kg %.4f m/s (m_eff %.1f kg), 1440 kg %.4f m/s (predicted %.4f), 72 kg %.4f m/s; "
                "eps %.4f, 72 kg %.4f\n",
                kEnd * 1e3, dv1, m_eff, dv2, predicted, v3.back() - v3.front(), eps, eps_light);
    occ_test::record(test, "1440 kg: speed loss vs v0 m_eff / (M + m_eff) from the 720 kg run", std::abs(dv2 / predicted - 1), 2 * eps, "relative");
    EXPECT_LT(std::abs(dv2 / predicted - 1), 2 * eps) << dv2 << " vs " << predicted;
    const Criteria c1 = criteria(*heavy.file), c2 = criteria(*double_mass.file), c3 = criteria(*light.file);
    // the file's criteria are these (the solver's INJURY.TTI and INJURY.PEAK, the same filter)
    for (const auto& inj : heavy.file->injuries()) {
        if (inj.name == "TTI_d") {
            EXPECT_NEAR(inj.value, c1.tti, 1e-9 * c1.tti);
        }
        if (inj.name == "Pelvis_peak_y") {
            EXPECT_NEAR(inj.value, c1.pelvis, 1e-9 * c1.pelvis);
        }
    }
    struct Row {
        const char* name;
        double c1, c2, c3, time;
    };
    for (const Row& row : {Row{"pelvis peak", c1.pelvis, c2.pelvis, c3.pelvis, c1.pelvis_time}, Row{"TTI(d)", c1.tti, c2.tti, c3.tti, c1.tti_time}}) {
        const double change = std::abs(row.c2 / row.c1 - 1), change_light = std::abs(row.c3 / row.c1 - 1);
        std::printf("%s: 720 kg %.2f g (at %.2f ms), 1440 kg %.2f g (%+.2f %%, bound %.2f %%), 72 kg %.2f g (%+.2f %%)\n", row.name,
                    row.c1, row.time * 1e3, row.c2, 100 * (row.c2 / row.c1 - 1), 200 * eps, row.c3, 100 * (row.c3 / row.c1 - 1));
        occ_test::record(test, std::string(row.name) + ": change from 720 to 1440 kg (bound: 2 x the speed change)", change, 2 * eps, "relative");
        EXPECT_LE(change, 2 * eps) << row.name;
        // 72 kg: beyond what any heavy impactor allows, and many times the 1440 kg change
        occ_test::record(test, std::string(row.name) + ": heavy-impactor bound / change from 720 to 72 kg", 2 * eps / change_light, 1.0, "-");
        occ_test::record(test, std::string(row.name) + ": change 720 to 1440 kg / change 720 to 72 kg", change / change_light, 1.0 / 3, "-");
        EXPECT_GT(change_light, 2 * eps) << row.name;
        EXPECT_GT(change_light, 3 * change) << row.name;
    }
}

// Tests 18 (the dummy 3 cm higher) and 20 (00/100/00 without jacket, at 5 m/s): momentum,
// energy and onsets. In 18 the abdomen plate is the first to strike: its lower edge covers the
// pelvis' top 16 mm, 1.5 mm from the skin, 50 mm ahead of the pelvis plate; in 20 the thorax plate
// strikes the rib pads (no arm foam: it went with the jacket) 1.5 mm away, the pelvis plate the
// skin 5.5 mm away, and the abdomen plate, 100 mm ahead, strikes nothing.
TEST(DotsidEbs, MomentumEnergyAndOnsetsOfTests18And20) {
    const std::string test = occ_test::current_test();
    const EbsRun high = run("ebs_00_150_100_high.xml", "00/150/100 3 cm up");
    const EbsRun jacketless = run("ebs_00_100_00.xml", "00/100/00 no jacket");
    for (const EbsRun* r : {&high, &jacketless}) {
        ASSERT_TRUE(r->result.completed) << r->label << ": " << r->result.message;
        SCOPED_TRACE(r->label);
        impactor_loses_the_contacts_impulse(*r, test);
        runs_and_balances_its_energy(*r, test);
    }
    EXPECT_NEAR(jacketless.speed, 5.0, 1e-12);
    {
        SCOPED_TRACE("onsets, 3 cm up");
        contacts_start_when_the_geometry_closes(high, test, {0.0, 0.150, 0.100},
                                                {{"AbdomenPlate_pelvis_load", kAbdomenPlate, kPelvisSkin, "PelvisCrest_pos"},
                                                 {"PelvisPlate_load", kPelvisPlate, kPelvisSkin, "PelvisSide_pos"},
                                                 {"ThoraxPlate_load", kThoraxPlate, kArmFoam, "ArmFoamFace_pos"}},
                                                {"AbdomenPlate_arm_load"});
        EXPECT_GT(z_range(high.model, kPelvisSkin).second, z_range(high.model, kAbdomenPlate).first);
    }
    {
        SCOPED_TRACE("onsets, 00/100/00");
        contacts_start_when_the_geometry_closes(jacketless, test, {0.0, 0.100, 0.0},
                                                {{"ThoraxPlate_load", kThoraxPlate, kRibPads, "RibPadFace_pos"},
                                                 {"PelvisPlate_load", kPelvisPlate, kPelvisSkin, "PelvisSide_pos"}},
                                                {"AbdomenPlate_pelvis_load"});
        EXPECT_LT(z_range(jacketless.model, kPelvisSkin).second, z_range(jacketless.model, kAbdomenPlate).first);
    }
}
