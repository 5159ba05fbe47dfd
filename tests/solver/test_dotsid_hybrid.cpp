// The hybrid DoTSID (decks/dotsid/dotsid_dummy.xml) and its LGI 50/00/00 deck
// (decks/lgi/lgi_50_00_00.xml): the generated meshes are the committed ones, no element starts
// badly shaped, the inertia compensation reaches the segment table, the FE parts sit where
// their bodies put them, and the impact obeys what must hold whatever the calibration
// (docs/dotsid.md sections 9 and 10).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/reader.hpp"
#include "parser/index.hpp"
#include "solver/contact/contact_fe.hpp"
#include "solver/fe/mesh_quality.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

namespace fs = std::filesystem;
using namespace occ;
using occ::solver::Vec3;
using occ::solver::testing::onset;

namespace {

const std::string kSource = OCC_SOURCE_DIR;
const std::string kLgi = kSource + "/decks/lgi/lgi_50_00_00.xml";

solver::Model compile_deck(const std::string& path) {
    parser::Deck deck = parser::read_deck(path);
    parser::DeckIndex ix(deck);
    return solver::compile(ix);
}

using occ::solver::testing::slurp;

int body(const solver::Model& m, const std::string& name) {
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
        if (m.bodies[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no body " << name;
    return 0;
}

}  // namespace

// decks/tools/dotsid_mesh regenerates every committed mesh byte for byte: the meshes in decks/
// are the generator's, and a change to one without the other fails here.
TEST(DotsidHybrid, MeshesRegenerateIdentically) {
    const fs::path out = fs::temp_directory_path() / ("occ_meshes_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const std::string cmd = std::string(OCC_MESH_GENERATOR) + " " + out.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (!e.is_regular_file()) continue;
        const fs::path rel = fs::relative(e.path(), out);
        const fs::path committed = fs::path(kSource) / "decks" / rel;
        ASSERT_TRUE(fs::exists(committed)) << rel << " is generated but not committed";
        EXPECT_TRUE(slurp(e.path()) == slurp(committed)) << rel << " differs from the generator's output: run `build/release/dotsid_mesh decks`";
        ++files;
    }
    EXPECT_GE(files, 5);
    for (const char* dir : {"decks/dotsid/mesh", "decks/lgi/mesh", "decks/sled/mesh", "decks/vehicle/mesh"})
        for (const auto& e : fs::directory_iterator(fs::path(kSource) / dir))
            EXPECT_TRUE(fs::exists(out / fs::relative(e.path(), fs::path(kSource) / "decks")))
                << e.path() << " is committed but no longer generated";
    fs::remove_all(out);
}

// Every part of the dummy and the impactor starts well shaped: scaled Jacobian above 0.5 and
// aspect ratio below 4 (solver/fe/mesh_quality.hpp; crash-model quality criteria ask for about
// 0.3 to 0.5 and 5). Each part's worst is recorded in docs/verification.md.
TEST(DotsidHybrid, NoElementStartsBadlyShaped) {
    const solver::Model m = compile_deck(kLgi);
    const std::vector<solver::fe::PartQuality> q = solver::fe::part_quality(m.fe);
    ASSERT_GE(q.size(), 5u);
    // every part of the dummy is judged, the abdominal insert's foam and skin too
    for (const char* part : {"/DoTSID/Abdomen_fem/AbdomenFoam_prt", "/DoTSID/Abdomen_fem/AbdomenSkin_prt"})
        EXPECT_TRUE(std::any_of(q.begin(), q.end(), [&](const solver::fe::PartQuality& p) {
            return m.fe.parts[static_cast<std::size_t>(p.part)].name == part;
        })) << part << " is not judged";
    const std::string t = occ_test::current_test();
    for (const auto& p : q) {
        const std::string& name = m.fe.parts[static_cast<std::size_t>(p.part)].name;
        occ_test::record(t, name + ": 1 - worst scaled Jacobian (element " + std::to_string(p.worst_jacobian_element_id) + ")",
                         1 - p.worst_jacobian, 0.5, "-");
        occ_test::record(t, name + ": worst aspect ratio (element " + std::to_string(p.worst_aspect_element_id) + ")",
                         p.worst_aspect, 4, "-");
        EXPECT_GT(p.worst_jacobian, 0.5) << name << " element " << p.worst_jacobian_element_id;
        EXPECT_LT(p.worst_aspect, 4) << name << " element " << p.worst_aspect_element_id;
    }
}

// Inertia compensation (thesis 3.3.1): each segment's body with its supported nodes and the
// free nodes of its partly supported parts reproduces the segment table (dotsid-data.md
// section 1) to three significant digits; the dummy's total is the multibody dummy's.
TEST(DotsidHybrid, SegmentsReachTheTableToThreeDigits) {
    const solver::Model m = compile_deck(kLgi);
    const solver::Model mb = compile_deck(kSource + "/decks/dotsid/dotsid_mb.xml");
    auto segment = [](const solver::Body& b) {
        return solver::combine(solver::combine(b.own, b.fe, +1), b.fe_attached, +1);
    };
    // FE on the pelvis (flesh, skin), the thoracic spine (arm foam), the ribs (rib pads)
    for (const char* name : {"/DoTSID/Pelvis_bod", "/DoTSID/Thorax_bod", "/DoTSID/Ribs_L_bod"}) {
        const solver::Body& b = m.bodies[static_cast<std::size_t>(body(m, name))];
        ASSERT_TRUE(b.compensate) << name;
        EXPECT_GT(b.fe.mass + b.fe_attached.mass, 0.1) << name << " carries no FE";
        const solver::MassProperties s = segment(b);
        const std::string t = occ_test::current_test();
        occ_test::record(t, std::string(name) + ": mass vs segment table", std::abs(s.mass - b.target.mass) / b.target.mass, 5e-4, "relative");
        EXPECT_LT(std::abs(s.mass - b.target.mass), 5e-4 * b.target.mass) << name;
        EXPECT_LT((s.com - b.target.com).norm(), 5e-5) << name;
        for (int k = 0; k < 3; ++k)
            EXPECT_LT(std::abs(s.inertia(k, k) - b.target.inertia(k, k)), 5e-4 * b.target.inertia(k, k)) << name << " I" << k;
    }
    // The upper torso (bodies 4, 15-18 with the arm foam and rib pads) against table 2.6's 29.600 kg,
    // the pelvis (its flesh and skin included) against table 2.3's 13.845 kg.
    double upper = 0;
    for (const char* name : {"/DoTSID/Thorax_bod", "/DoTSID/Damper_bod", "/DoTSID/DamperRod_bod", "/DoTSID/Ribs_L_bod",
                             "/DoTSID/Sternum_bod"})
        upper += segment(m.bodies[static_cast<std::size_t>(body(m, name))]).mass;
    EXPECT_NEAR(upper, 29.600, 0.05);
    EXPECT_NEAR(segment(m.bodies[static_cast<std::size_t>(body(m, "/DoTSID/Pelvis_bod"))]).mass, 13.845, 0.005);
    // Whole dummy: the bodies the kernel moves plus every free FE node of the dummy's FE models;
    // the abdominal insert (free FE, no segment's: table 2.3 lists it apart, 1.455 kg) on top of
    // the multibody dummy's 83.155 kg.
    auto insert_node = [&](std::size_t n) { return m.fe.models[static_cast<std::size_t>(m.fe.node_model[n])].name == "/DoTSID/Abdomen_fem"; };
    double hybrid = 0, multibody = 0, insert = 0;
    for (const auto& b : m.bodies)
        if (b.system == m.bodies[static_cast<std::size_t>(body(m, "/DoTSID/Pelvis_bod"))].system) hybrid += b.mass;
    for (std::size_t n = 0; n < m.fe.node_ids.size(); ++n)
        if (!m.fe.node_supported[n] && m.fe.models[static_cast<std::size_t>(m.fe.node_model[n])].name.rfind("/DoTSID/", 0) == 0)
            (insert_node(n) ? insert : hybrid) += m.fe.mass[n];
    for (const auto& b : mb.bodies) multibody += b.mass;
    EXPECT_NEAR(hybrid, multibody, 1e-9 * multibody);
    EXPECT_NEAR(insert, 1.455, 5e-4 * 1.455);
    occ_test::record(occ_test::current_test(), "whole hybrid dummy with the insert vs 83.155 + 1.455 kg (section 1's about 84.6)",
                     std::abs(hybrid + insert - 84.61) / 84.61, 5e-4, "relative");
    // ... and its centre of gravity in the reference position (the insert left out) is the multibody dummy's
    auto centre = [](const solver::Model& model, bool with_fe) {
        solver::mb::MbState st;
        solver::mb::init(model, st);
        double mass = 0;
        Vec3 c = Vec3::Zero();
        for (std::size_t b = 0; b < model.bodies.size(); ++b)
            if (model.bodies[b].system == 0) mass += model.bodies[b].mass, c += model.bodies[b].mass * st.body_com[b];
        if (with_fe)
            for (std::size_t n = 0; n < model.fe.node_ids.size(); ++n)
                if (!model.fe.node_supported[n] && model.fe.models[static_cast<std::size_t>(model.fe.node_model[n])].system == 0 &&
                    model.fe.models[static_cast<std::size_t>(model.fe.node_model[n])].name != "/DoTSID/Abdomen_fem")
                    mass += model.fe.mass[n], c += model.fe.mass[n] * Vec3(model.fe.x0[3 * n], model.fe.x0[3 * n + 1], model.fe.x0[3 * n + 2]);
        return Vec3(c / mass);
    };
    const double dc = (centre(m, true) - centre(mb, false)).norm();
    occ_test::record(occ_test::current_test(), "whole dummy's centre of gravity, hybrid vs multibody, m", dc, 1e-12, "m");
    EXPECT_LT(dc, 1e-12);
}

// The meshes go where their bodies are: the pelvis skin rests on the bench (its mid-surface half
// its 2 mm above the seat, z = 0), the arm foam's outer face is 2 mm from the leading plate,
// the rib pads' inner face lies on the ribs (their nodes move with Ribs_L_bod).
TEST(DotsidHybrid, PartsSitWhereTheirBodiesAre) {
    const solver::Model m = compile_deck(kLgi);
    auto extent = [&](const std::string& part, int axis, bool lowest) {
        double v = lowest ? 1e9 : -1e9;
        for (const auto& b : m.fe.blocks) {
            if (m.fe.parts[static_cast<std::size_t>(b.part)].name != part) continue;
            for (int n : b.nodes) {
                const double x = m.fe.x0[3 * static_cast<std::size_t>(n) + static_cast<std::size_t>(axis)];
                v = lowest ? std::min(v, x) : std::max(v, x);
            }
        }
        return v;
    };
    EXPECT_NEAR(extent("/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt", 2, true), 0.001, 1e-12);
    EXPECT_NEAR(extent("/DoTSID/ArmFoam_L_fem/ArmFoam_prt", 1, false), 0.266, 1e-12);
    EXPECT_NEAR(extent("/LGI/ThoraxPlate_fem/Face_prt", 1, true), 0.268, 1e-12);
    EXPECT_NEAR(extent("/LGI/PelvisPlate_fem/Face_prt", 1, true), 0.318, 1e-12);
    // `check` reports the skin's seat nodes as lying on the bench, not into it (their depth is
    // the coordinates' round-off), and no contact starting with a penetration
    const std::string summary = solver::contact::fe_contact_summary(m);
    EXPECT_NE(summary.find("node(s) start on it (touching, to round-off)"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("start penetrating"), std::string::npos) << summary;
    // the thorax plate covers both rib accelerometers' heights (0.374 and 0.494 above the seat)
    EXPECT_LT(extent("/LGI/ThoraxPlate_fem/Face_prt", 2, true), 0.374);
    EXPECT_GT(extent("/LGI/ThoraxPlate_fem/Face_prt", 2, false), 0.494);
}

namespace {

// One run of the LGI 50/00/00 deck to 45 ms (the T12 peak is at about 40 ms), shared by the
// plausibility tests.
struct LgiRun {
    solver::RunResult result;
    std::unique_ptr<output::RunFile> file;
};

const LgiRun& lgi_run() {
    static LgiRun r = [] {
        LgiRun run;
        solver::Model model = compile_deck(kLgi);
        // Outputs at every multibody step: the first touch is a spike of one or two cycles (the
        // plate bringing the arm foam's first nodes to its speed), after which those nodes fly
        // ahead of it for some 60 us before the next ones engage; the deck's 0.1 ms can fall in
        // that gap and read the onset a sample late, and would count the spike as 0.1 ms wide in
        // the impulse.
        model.control.output_step = model.control.time_step;
        const fs::path out = fs::temp_directory_path() / ("occ_lgi_" + std::to_string(::getpid()) + ".h5");
        {
            output::RunWriter w(out.string(), output::RunInfo{kLgi, "0"});
            solver::RunOptions o;
            o.end_time = 0.045;
            run.result = solver::simulate(model, w, o);
        }
        run.file = std::make_unique<output::RunFile>(out.string());
        return run;
    }();
    return r;
}

}  // namespace

namespace {

// The run completes and its energy balance closes: every joule the impactor brings in is
// kinetic, internal (foam, skin), hourglass, contact or restraint energy, to 0.5 % of the
// impact energy (the coupling's one-step lag and the contacts' order-h work).
void runs_and_balances_its_energy(const LgiRun& r, const std::string& test) {
    const std::vector<double> bal = r.file->energy("balance_error"), hg = r.file->energy("hourglass"),
                              contact = r.file->energy("contact");
    const double E0 = 0.5 * 35.95 * 6.3 * 6.3;
    double worst = 0, hg_low = 0, contact_low = 0;
    for (double b : bal) worst = std::max(worst, std::abs(b));
    for (double h : hg) hg_low = std::min(hg_low, h);
    for (double c : contact) contact_low = std::min(contact_low, c);
    occ_test::record(test, "energy balance error / impact energy", worst / E0, 5e-3, "relative");
    occ_test::record(test, "-(lowest hourglass energy) / impact energy", -hg_low / E0, 1e-3, "relative");
    occ_test::record(test, "-(lowest contact energy) / impact energy", -contact_low / E0, 1e-3, "relative");
    EXPECT_LT(worst, 5e-3 * E0);
    // neither the hourglass control nor the contacts give back more than they took
    EXPECT_GT(hg_low, -1e-3 * E0);
    EXPECT_GT(contact_low, -1e-3 * E0);
}

// Momentum: the impactor (probe and plates, one rigid body along y) loses exactly the impulse
// of the three plate contacts (OUTPUT_CONTACT: the force on the dummy's nodes), to 1 % (the
// outputs sampled every 0.1 ms, the trapezoidal rule over them); and the dummy's effective mass,
// from the impactor's speed change as if the two ended at one speed, lies between the struck
// side's parts (ribs and pelvis: 25 kg) and the whole dummy (83.2 kg).
void impactor_loses_the_contacts_impulse(const LgiRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time(), v = r.file->component("Probe_vel", "Y"),
                              ft = r.file->component("ThoraxPlate_contact", "Y"),
                              fp = r.file->component("PelvisPlate_contact", "Y"),
                              fa = r.file->component("AbdomenPlate_contact", "Y");   // the insert, from 27 ms
    double impulse = 0;
    for (std::size_t i = 1; i < t.size(); ++i)
        impulse += 0.5 * (t[i] - t[i - 1]) * (ft[i] + ft[i - 1] + fp[i] + fp[i - 1] + fa[i] + fa[i - 1]);
    const double m = 35.95, dp = m * (v.back() - v.front());   // along y: v0 = -6.3, slowing: dp > 0
    ASSERT_GT(dp, 10.0);
    // the force on the dummy is along -y: the impactor feels +y
    const double err = std::abs(dp + impulse) / dp;
    occ_test::record(test, "impactor momentum change vs contact impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << "dp " << dp << " impulse " << impulse;
    const double v1 = -v.back(), m_eff = m * (6.3 - v1) / v1;
    occ_test::record(test, "dummy effective mass at 45 ms, kg", m_eff, 83.2, "kg");
    EXPECT_GT(m_eff, 25.0);
    EXPECT_LT(m_eff, 83.2);
}

// Contact onsets against geometry and speed: the thorax plate's face (its NULL membrane 1 mm
// thick: 0.5 mm in front of its mid-plane) starts 1.5 mm from the arm foam, so its load rises at
// 1.5 mm / 6.3 m/s = 0.238 ms (its force shows one 10 us step later: 0.25 ms); the pelvis plate
// touches when its face, moved by the probe's travel (the integral of its speed), meets the
// pelvis skin, moved by the pelvis' own lateral travel: the gap closed then to within one
// 0.1 ms of travel and 2 mm (the pelvis rolls as well as slides: its side's travel at
// the plate is not quite the H-point's).
void contacts_start_when_the_geometry_closes(const LgiRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time();
    // the first sample with a load (a contact's force is exactly zero before it touches): the
    // first struck nodes bounce ahead of a plate (the penalty's restitution, 16 %) and the load
    // flickers for a few cycles, so a load held over several samples comes late
    const double thorax_on = onset(t, r.file->component("ThoraxPlate_contact", "RES"), 1.0, 1);
    EXPECT_GT(thorax_on, 0.00023);
    // 1.5 mm / 6.3 m/s = 0.238 ms; the penetration found at the end of that step pushes in the
    // next one, and shows in the sample after it (0.25 ms)
    EXPECT_LT(thorax_on, 0.000238 + 2e-5 + 1e-6);
    const double pelvis_on = onset(t, r.file->component("PelvisPlate_contact", "RES"), 1.0, 1);
    ASSERT_LT(pelvis_on, 0.045) << "the pelvis plate never arrived";
    const std::vector<double> v = r.file->component("Probe_vel", "Y"), yp = r.file->component("Pelvis_pos", "Y");
    double travel = 0;
    std::size_t i = 1;
    for (; i < t.size() && t[i] <= pelvis_on + 1e-12; ++i) travel += 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
    // face at 0.318 - 0.0005 + travel (travel < 0), the skin's outer face at 0.180 + 0.001 + the pelvis' travel
    const double gap = 0.3175 + travel - (0.181 + (yp[i - 1] - yp.front()));
    occ_test::record(test, "|pelvis plate to skin| when its load starts, m", std::abs(gap), 0.002 + 6.3e-4, "m");
    EXPECT_LT(std::abs(gap), 0.002 + 6.3 * 1e-4) << "onset " << pelvis_on << " s";
}

// The source's reading of a thorax-leading impact (thesis 4.2.2, 50/00/00): the load goes from
// the thorax plate through the arm foam into the ribs, then through the damper to the spine (the
// rib accelerations rise before the T12's), and the pelvis responds only when its own plate
// arrives (its acceleration stays below 5 g until the pelvis plate's load starts).
void ribs_lead_the_spine_and_the_pelvis_waits_for_its_plate(const LgiRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time();
    const double g = 9.81;
    const double rib = std::min(onset(t, r.file->component("Rib_up_acc", "Y"), 10 * g),
                                onset(t, r.file->component("Rib_low_acc", "Y"), 10 * g));
    const double spine = onset(t, r.file->component("T12_acc", "Y"), 10 * g);
    EXPECT_LT(rib + 1e-3, spine) << "ribs " << rib << " s, T12 " << spine << " s";
    const double plate = onset(t, r.file->component("PelvisPlate_contact", "RES"), 1.0);
    const std::vector<double> ap = r.file->component("Pelvis_acc", "Y");
    double before = 0, after = 0;
    for (std::size_t i = 0; i < t.size(); ++i) (t[i] < plate ? before : after) = std::max(t[i] < plate ? before : after, std::abs(ap[i]));
    occ_test::record(test, "rib rise minus T12 rise (10 g; ribs first: below -1 ms), s", rib - spine, -1e-3, "s");
    occ_test::record(test, "pelvis |a_y| before its plate arrives, g", before / g, 5, "g");
    EXPECT_LT(before, 5 * g);
    EXPECT_GT(after, 10 * g);
}

}  // namespace

// One run of the LGI 50/00/00 deck, four groups of checks: the run costs a minute, and CTest
// runs every TEST in a process of its own.
TEST(DotsidLgi, PlausibleWhateverTheCalibration) {
    const LgiRun& r = lgi_run();
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const std::string t = occ_test::current_test();
    {
        SCOPED_TRACE("energy");
        runs_and_balances_its_energy(r, t);
    }
    {
        SCOPED_TRACE("momentum");
        impactor_loses_the_contacts_impulse(r, t);
    }
    {
        SCOPED_TRACE("onsets");
        contacts_start_when_the_geometry_closes(r, t);
    }
    {
        SCOPED_TRACE("load path");
        ribs_lead_the_spine_and_the_pelvis_waits_for_its_plate(r, t);
    }
}

// The pelvis component test (decks/components/pelvis_35.xml): the pelvis held by its bracket
// (INITIAL.JOINT_STATUS LOCK given at the deck's root, on the included dummy's joint: the
// pelvis does not move), the 9.9 kg impactor at 3.5 m/s loses exactly the contact's impulse
// (1 %, the outputs' trapezoidal rule) and leaves slower than it came (the foam's hysteresis:
// the rebound speed below the impact speed), the energy balance within 0.5 % of the impact
// energy. The outputs are taken at every multibody step here (the deck's 0.1 ms would sample
// the first touch's two-cycle spike, as the face brings the skin's nodes to its speed, as if it
// lasted 0.1 ms: 1.9 % of the impulse).
TEST(DotsidPelvisComponent, ImpactorLosesTheContactsImpulseAndReboundsSlower) {
    const std::string deck = kSource + "/decks/components/pelvis_35.xml";
    solver::Model model = compile_deck(deck);
    model.control.output_step = model.control.time_step;
    const fs::path out = fs::temp_directory_path() / ("occ_pelvis35_" + std::to_string(::getpid()) + ".h5");
    solver::RunResult result;
    {
        output::RunWriter w(out.string(), output::RunInfo{deck, "0"});
        result = solver::simulate(model, w, {});
    }
    ASSERT_TRUE(result.completed) << result.message;
    output::RunFile f(out.string());
    const std::vector<double> t = f.time(), v = f.component("Impactor_vel", "Y"), F = f.component("Face_force", "Y");
    double impulse = 0;
    for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (t[i] - t[i - 1]) * (F[i] + F[i - 1]);
    const double m = 9.9, dp = m * (v.back() - v.front());
    ASSERT_GT(dp, 3.5 * m * 0.5);   // at least half the impact momentum turned round
    const double err = std::abs(dp + impulse) / dp;
    const std::string tn = occ_test::current_test();
    occ_test::record(tn, "impactor momentum change vs contact impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << "dp " << dp << " impulse " << impulse;
    EXPECT_GT(v.back(), 0.0) << "the impactor did not rebound";
    occ_test::record(tn, "rebound speed / impact speed", v.back() / 3.5, 1.0, "-");
    EXPECT_LT(v.back(), 3.5);
    const std::vector<double> bal = f.energy("balance_error");
    double worst = 0;
    for (double b : bal) worst = std::max(worst, std::abs(b));
    const double E0 = 0.5 * m * 3.5 * 3.5;
    occ_test::record(tn, "energy balance error / impact energy", worst / E0, 5e-3, "relative");
    EXPECT_LT(worst, 5e-3 * E0);
    // the bracket: the root-level INITIAL.JOINT_STATUS locked the dummy's pelvis joint
    bool locked = false;
    for (const auto& j : model.joints) locked = locked || (j.name == "/DoTSID/Pelvis_jnt" && j.locked);
    EXPECT_TRUE(locked);
    fs::remove(out);
}
