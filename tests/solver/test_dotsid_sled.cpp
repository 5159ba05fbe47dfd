// The sled with a deformable barrier (decks/sled/sled_00_50_50.xml, thesis test 16, 4.3.1;
// docs/dotsid.md section 15): what must hold whatever the calibration, of the barrier's foams
// and of the dummy's. The barrier's parts start well shaped and where the stagger code puts
// them; the sled loses exactly the impulse its foam blocks pass to the dummy; the energy balance
// closes on the work the sled did; each block's load starts when the geometry and the speed say;
// the thorax is struck first, the ribs rise before the spine and the pelvis, and the pelvis only
// once its block arrives;
// no block is crushed through its depth; and a sled of 32767 kg is a prescribed motion, so the
// dummy ends carried at about the sled's speed. One run to kEnd = 30 ms of impact (the T12 has
// caught up with the sled by 28 ms). The sled starts at its speed, its blocks' free foam nodes
// with it (CONTROL_FE_MODEL INITIAL_MOTION; the first version of the deck had a 5 ms run-up).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/fe/mesh_quality.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

namespace fs = std::filesystem;
using namespace occ;

namespace {

const std::string kDeck = std::string(OCC_SOURCE_DIR) + "/decks/sled/sled_00_50_50.xml";
constexpr double kEnd = 0.030;   // s: the test run's end (the T12 at the sled's speed by 28 ms)
constexpr double kDepth = 0.100;         // the blocks' depth, m (decks/sled/mesh)
const std::string kThoraxBlock = "/Sled/ThoraxBlock_fem/Foam_prt", kAbdomenBlock = "/Sled/AbdomenBlock_fem/Foam_prt",
                  kPelvisBlock = "/Sled/PelvisBlock_fem/Foam_prt", kArmFoam = "/DoTSID/ArmFoam_L_fem/ArmFoam_prt",
                  kPelvisSkin = "/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt", kAbdomenSkin = "/DoTSID/Abdomen_fem/AbdomenSkin_prt";

solver::Model compile_deck() {
    parser::Deck deck = parser::read_deck(kDeck);
    parser::DeckIndex ix(deck);
    return solver::compile(ix);
}

// The nodes of a part (global FE indices, sorted, unique).
std::vector<int> part_nodes(const solver::Model& m, const std::string& part) {
    std::vector<int> nodes;
    for (const auto& b : m.fe.blocks)
        if (m.fe.parts[static_cast<std::size_t>(b.part)].name == part) nodes.insert(nodes.end(), b.nodes.begin(), b.nodes.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    EXPECT_FALSE(nodes.empty()) << "no part " << part;
    return nodes;
}

using occ::solver::testing::face_y;
using occ::solver::testing::z_range;

// The first sample from which |x| stays above `level` for three samples (the size when never):
// test_deck_util.hpp's onset, as a sample index.
std::size_t onset(const std::vector<double>& t, const std::vector<double>& x, double level) {
    const double at = occ::solver::testing::onset(t, x, level);
    return static_cast<std::size_t>(std::find(t.begin(), t.end(), at) - t.begin());
}

struct SledRun {
    solver::Model model;
    solver::RunResult result;
    std::shared_ptr<void> cleanup;
    std::unique_ptr<output::RunFile> file;
    double mass = 0;    // the impactor's: the /Sled bodies (with their supported nodes) and the free foam nodes
    double speed = 0;   // its speed at the start
};

// One run of the deck to kEnd, the outputs at every multibody step (the momentum check integrates
// the contact forces; the deck's 0.1 ms would sample the first touch's two-cycle spike as if it
// lasted 0.1 ms).
const SledRun& sled_run() {
    static SledRun r = [] {
        SledRun run;
        run.model = compile_deck();
        run.model.control.output_step = run.model.control.time_step;
        for (const auto& b : run.model.bodies)
            if (b.name.rfind("/Sled/", 0) == 0) run.mass += b.mass;
        for (int i = 0; i < run.model.fe.node_count(); ++i) {
            const auto& info = run.model.fe.models[static_cast<std::size_t>(run.model.fe.node_model[static_cast<std::size_t>(i)])];
            if (info.name.rfind("/Sled/", 0) == 0 && !run.model.fe.node_supported[static_cast<std::size_t>(i)])
                run.mass += run.model.fe.mass[static_cast<std::size_t>(i)];
        }
        const fs::path out = fs::temp_directory_path() / ("occ_sled_" + std::to_string(::getpid()) + ".h5");
        const auto t0 = std::clock();
        {
            output::RunWriter w(out.string(), output::RunInfo{kDeck, "0"});
            solver::RunOptions o;
            o.end_time = kEnd;
            run.result = solver::simulate(run.model, w, o);
        }
        std::printf("sled 00/50/50 to %.0f ms: %.1f s of CPU, %lld steps\n", kEnd * 1e3, double(std::clock() - t0) / CLOCKS_PER_SEC,
                    static_cast<long long>(run.result.steps));
        run.cleanup = std::shared_ptr<void>(nullptr, [out](void*) { fs::remove(out); });
        run.file = std::make_unique<output::RunFile>(out.string());
        run.speed = -run.file->component("Sled_vel", "Y").front();
        return run;
    }();
    return r;
}

}  // namespace

// The barrier's parts (compiled, not run): every foam block's elements start well shaped
// (scaled Jacobian above 0.5, aspect ratio below 4: DotsidHybrid.NoElementStartsBadlyShaped's
// thresholds, which compiles the LGI deck and so never sees these parts); the blocks' struck
// faces lie ahead of the thorax block's by the stagger code 00/50/50 (to 1e-9 m: the deck's
// arithmetic), each block is its mesh's 100 mm deep, the first block to arrive is 2 mm
// (SLED_GAP) from what it strikes at the start, and the thorax block is that one (the arm foam
// stands 85 mm proud of the pelvis skin, more than the pelvis block's 50 mm lead, and 96 mm proud
// of the abdominal insert); the abdomen block passes between the pelvis and the arm foam, within
// the insert's height; the impactor weighs the thesis' 32767 kg, the sled body,
// plates and foam together (to 1e-12 relative).
TEST(DotsidSled, BarrierPartsStartWellShapedWhereTheStaggerPutsThem) {
    const std::string test = occ_test::current_test();
    const solver::Model m = compile_deck();
    int blocks = 0;
    for (const auto& p : solver::fe::part_quality(m.fe)) {
        const std::string& name = m.fe.parts[static_cast<std::size_t>(p.part)].name;
        if (name.rfind("/Sled/", 0) != 0) continue;
        ++blocks;
        occ_test::record(test, name + ": 1 - worst scaled Jacobian", 1 - p.worst_jacobian, 0.5, "-");
        occ_test::record(test, name + ": worst aspect ratio", p.worst_aspect, 4, "-");
        EXPECT_GT(p.worst_jacobian, 0.5) << name << " element " << p.worst_jacobian_element_id;
        EXPECT_LT(p.worst_aspect, 4) << name << " element " << p.worst_aspect_element_id;
    }
    EXPECT_EQ(blocks, 3);
    const double yt = face_y(m, kThoraxBlock, false), ya = face_y(m, kAbdomenBlock, false), yp = face_y(m, kPelvisBlock, false);
    EXPECT_NEAR(yt - ya, 0.050, 1e-9);
    EXPECT_NEAR(yt - yp, 0.050, 1e-9);
    for (const std::string& b : {kThoraxBlock, kAbdomenBlock, kPelvisBlock}) {
        EXPECT_NEAR(face_y(m, b, true) - face_y(m, b, false), kDepth, 1e-9) << b;
    }
    const double gap_thorax = yt - face_y(m, kArmFoam, true), gap_pelvis = yp - face_y(m, kPelvisSkin, true),
                 gap_abdomen = ya - face_y(m, kAbdomenSkin, true);
    occ_test::record(test, "|thorax block to arm foam at the start - 2 mm|, m", std::abs(gap_thorax - 0.002), 1e-9, "m");
    EXPECT_NEAR(gap_thorax, 0.002, 1e-9);
    EXPECT_GT(gap_pelvis, gap_thorax + 0.02) << "the pelvis block would strike first";
    EXPECT_GT(gap_abdomen, gap_thorax + 0.02) << "the abdomen block would strike first";
    const auto abdomen = z_range(m, kAbdomenBlock), pelvis = z_range(m, kPelvisSkin), arm = z_range(m, kArmFoam),
               insert = z_range(m, kAbdomenSkin);
    EXPECT_LT(pelvis.second, abdomen.first);
    EXPECT_GT(arm.first, abdomen.second);
    EXPECT_LT(insert.first, abdomen.first);
    EXPECT_GT(insert.second, abdomen.second);
    double mass = 0;
    for (const auto& b : m.bodies)
        if (b.name.rfind("/Sled/", 0) == 0) mass += b.mass;
    for (int i = 0; i < m.fe.node_count(); ++i)
        if (m.fe.models[static_cast<std::size_t>(m.fe.node_model[static_cast<std::size_t>(i)])].name.rfind("/Sled/", 0) == 0 &&
            !m.fe.node_supported[static_cast<std::size_t>(i)])
            mass += m.fe.mass[static_cast<std::size_t>(i)];
    EXPECT_NEAR(mass, 32767, 32767 * 1e-12);
}

namespace {

// Momentum: the impactor (sled, plates and foam on a frictionless rail, no gravity along it)
// loses exactly the impulse its blocks' contacts pass to the dummy (OUTPUT_CONTACT: the force on
// the dummy's nodes; the impactor feels the opposite), to 1 %: the trapezoidal rule over
// outputs at every step, and its momentum taken as its whole mass at the sled's speed, which
// its free foam nodes leave by at most their 0.35 kg times their speed relative to the sled (a
// few m/s where the face is struck, zero behind it: below 0.4 % of the ~800 N s it passes on).
void sled_loses_the_blocks_impulse(const SledRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time(), v = r.file->component("Sled_vel", "Y");
    double impulse = 0;
    for (const char* c : {"ThoraxBlock_load", "ThoraxBlock_rib_load", "PelvisBlock_load", "AbdomenBlock_load",
                          "AbdomenBlock_pelvis_load", "AbdomenBlock_arm_load"}) {
        const std::vector<double> f = r.file->component(c, "Y");
        for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (t[i] - t[i - 1]) * (f[i] + f[i - 1]);
    }
    const double dp = r.mass * (v.back() - v.front());   // along y: v0 < 0, slowing: dp > 0
    ASSERT_GT(dp, 100.0);
    const double err = std::abs(dp + impulse) / dp;
    std::printf("sled: momentum change %.2f N s, the blocks' impulse on the dummy %.2f N s, speed loss %.4f m/s\n", dp, -impulse,
                v.back() - v.front());
    occ_test::record(test, "sled momentum change vs its blocks' contact impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << "dp " << dp << " impulse " << impulse;
}

// Energy: kinetic + internal + hourglass + contact (friction and the penalty's damping) +
// restraint + potential balance the external work to 0.5 % of the work the sled did (its
// kinetic energy lost: 32767 kg keeps 99.5 % of its 1.7 MJ, so the errors, which scale with the
// work done on the dummy, are judged against that work, as the EBS test does); neither the
// contacts nor the hourglass control give back more than they took (above -0.1 % of it); the
// blocks absorb energy (their internal energy positive by the end).
void energy_balances_on_the_sleds_work(const SledRun& r, const std::string& test) {
    const std::vector<double> bal = r.file->energy("balance_error"), hg = r.file->energy("hourglass"),
                              contact = r.file->energy("contact"), v = r.file->component("Sled_vel", "Y"),
                              te = r.file->energy_time();
    ASSERT_FALSE(te.empty());
    double worst = 0, hg_low = 0, contact_low = 0;
    for (std::size_t i = 0; i < bal.size(); ++i) worst = std::max(worst, std::abs(bal[i] - bal.front()));
    for (double h : hg) hg_low = std::min(hg_low, h);
    for (double c : contact) contact_low = std::min(contact_low, c);
    const double W = 0.5 * r.mass * (v.front() * v.front() - v.back() * v.back());
    std::printf("sled: work on the dummy %.1f J, balance error %.3f J, lowest contact %.3f J, lowest hourglass %.3f J\n", W, worst,
                contact_low, hg_low);
    ASSERT_GT(W, 1000.0);
    occ_test::record(test, "energy balance error / the sled's work", worst / W, 5e-3, "relative");
    occ_test::record(test, "-(lowest contact energy) / the sled's work", -contact_low / W, 1e-3, "relative");
    occ_test::record(test, "-(lowest hourglass energy) / the sled's work", -hg_low / W, 1e-3, "relative");
    EXPECT_LT(worst, 5e-3 * W);
    EXPECT_GT(contact_low, -1e-3 * W);
    EXPECT_GT(hg_low, -1e-3 * W);
    for (const char* block : {"ThoraxBlock_energy", "PelvisBlock_energy"}) {
        const double e = r.file->component(block, "Foam_prt_INTERNAL").back();
        EXPECT_GT(e, 1.0) << block;
    }
}

// Onsets from the geometry and the speed: each block's load starts at the output sample where
// the gap between its struck face and the surface it strikes, both at their start, is closed
// by the sled's travel less the struck point's own lateral travel (a point of its body), to
// 2 mm (the EBS test's: the 1 N threshold may see a first touch a sample late, and a face
// deforms before its block arrives when the body under it is already loaded); the thorax block
// strikes first (2 mm: 0.2 ms at 10.2 m/s), the pelvis block after the sled's 50 mm stagger
// less the 85 - 50 mm the arm foam stands proud (37 mm: 3.6 ms), the abdomen block the abdominal
// insert after 48 mm (4.7 ms; the insert is free, its point taken on the pelvis it rests on).
// The abdomen block's contacts with the pelvis skin and the arm foam (what might move into its
// path) stay below 1 N throughout the test's 30 ms.
struct Strike {
    std::string load, block, target, body_pos;
};
std::map<std::string, std::size_t> contacts_start_when_the_geometry_closes(const SledRun& r, const std::string& test) {
    const std::vector<double> t = r.file->time(), v = r.file->component("Sled_vel", "Y");
    std::vector<double> travel(t.size(), 0.0);   // the sled's, along -y
    for (std::size_t i = 1; i < t.size(); ++i) travel[i] = travel[i - 1] - 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
    std::map<std::string, std::size_t> on;
    for (const Strike& s : {Strike{"ThoraxBlock_load", kThoraxBlock, kArmFoam, "ArmFoamFace_pos"},
                            Strike{"PelvisBlock_load", kPelvisBlock, kPelvisSkin, "PelvisSide_pos"},
                            Strike{"AbdomenBlock_load", kAbdomenBlock, kAbdomenSkin, "AbdomenSide_pos"}}) {
        const double gap = face_y(r.model, s.block, false) - face_y(r.model, s.target, true);
        EXPECT_GT(gap, 0.0) << s.load << " starts penetrating";
        const std::size_t i = onset(t, r.file->component(s.load, "RES"), 1.0);
        EXPECT_LT(i, t.size()) << s.load << " never starts (gap " << gap << " m)";
        if (i == 0 || i >= t.size()) continue;
        on[s.load] = i;
        const std::vector<double> y = r.file->component(s.body_pos, "Y");
        auto closing = [&](std::size_t j) { return travel[j] + (y[j] - y.front()); };
        const double miss = std::max({0.0, gap - closing(i), closing(i - 1) - gap});
        std::printf("%s starts at %.2f ms, gap %.2f mm at %.2f m/s (%.2f ms), closing %.2f / %.2f mm at the samples around\n",
                    s.load.c_str(), t[i] * 1e3, gap * 1e3, r.speed, gap / r.speed * 1e3, closing(i - 1) * 1e3, closing(i) * 1e3);
        occ_test::record(test, s.load + " onset, gap left unexplained by the travel, m", miss, 2e-3, "m");
        EXPECT_LT(miss, 2e-3) << s.load << " at " << t[i] << " s, gap " << gap;
    }
    for (const char* c : {"AbdomenBlock_pelvis_load", "AbdomenBlock_arm_load"}) {
        double worst = 0;
        for (double f : r.file->component(c, "RES")) worst = std::max(worst, std::abs(f));
        occ_test::record(test, std::string(c) + " (nothing in its path), peak N", worst, 1.0, "N");
        EXPECT_LT(worst, 1.0) << c;
    }
    return on;
}

// The order of events: the thorax block's load before the pelvis block's (the geometry above);
// the pelvis stays below 5 g until its block arrives (what moves it before is the lumbar spine's
// pull and the bench) and exceeds 10 g after; and, the thorax struck first, the ribs rise (10 g)
// before the T12 and the pelvis, as in the LGI 50/00/00 (the order for thorax-leading
// impacts). The first version of this test found the spine loaded from the pelvis first (ribs at
// 13.3 ms, T12 12.8 ms) and asserted that: the FE penalty was then made for the 10 us multibody
// step and was the softest link once the arm foam bottomed out (docs/dotsid.md 10.3). With the
// dummy's FE_MAX_STEP of 5 us the ribs rise at 6.1 ms, the pelvis at 9.3 ms, the T12 at 12.0 ms.
void events_in_their_order(const SledRun& r, const std::string& test, const std::map<std::string, std::size_t>& on) {
    ASSERT_EQ(on.size(), 3u);
    const std::vector<double> t = r.file->time();
    EXPECT_LT(on.at("ThoraxBlock_load"), on.at("PelvisBlock_load"));
    const double g = 9.81;
    const std::size_t rib = std::min(onset(t, r.file->component("Rib_up_acc", "Y"), 10 * g), onset(t, r.file->component("Rib_low_acc", "Y"), 10 * g));
    const std::size_t spine = onset(t, r.file->component("T12_acc", "Y"), 10 * g);
    const std::size_t pelvis = onset(t, r.file->component("Pelvis_acc", "Y"), 10 * g);
    ASSERT_LT(rib, t.size());
    ASSERT_LT(spine, t.size());
    ASSERT_LT(pelvis, t.size());
    std::printf("rises (10 g): pelvis %.2f ms, T12 %.2f ms, ribs %.2f ms\n", t[pelvis] * 1e3, t[spine] * 1e3, t[rib] * 1e3);
    occ_test::record(test, "rib rise minus T12 rise (10 g; ribs first: below 0), s", t[rib] - t[spine], 0, "s");
    occ_test::record(test, "rib rise minus pelvis rise (10 g; ribs first: below 0), s", t[rib] - t[pelvis], 0, "s");
    EXPECT_LT(t[rib], t[spine]);
    EXPECT_LT(t[rib], t[pelvis]);
    const std::size_t plate = on.at("PelvisBlock_load");
    const std::vector<double> ap = r.file->component("Pelvis_acc", "Y");
    double before = 0, after = 0;
    for (std::size_t i = 0; i < t.size(); ++i) (i < plate ? before : after) = std::max(i < plate ? before : after, std::abs(ap[i]));
    occ_test::record(test, "pelvis |a_y| before its block arrives, g", before / g, 5, "g");
    EXPECT_LT(before, 5 * g);
    EXPECT_GT(after, 10 * g);
}

// The barrier's crush: each struck block's nodes move towards their backing plate (relative to
// the sled) by more than 1 mm (the block did take load) and by less than its 100 mm depth (no
// node driven through the block onto or past its plate: a block that bottoms out has handed the
// dummy to a rigid wall), read from the kinematics frames (every 1 ms) against the sled's travel.
void blocks_crush_within_their_depth(const SledRun& r, const std::string& test) {
    const std::vector<std::size_t> shape = r.file->shape("/kinematics/node_coordinates");
    ASSERT_EQ(shape.size(), 3u);
    const std::size_t frames = shape[0], n = shape[1];
    ASSERT_EQ(n, static_cast<std::size_t>(r.model.fe.node_count()));
    const std::vector<double> xyz = r.file->read_doubles("/kinematics/node_coordinates"),
                              body = r.file->read_doubles("/kinematics/body_position");
    const std::vector<std::string> names = r.file->body_names();
    const std::size_t sled = static_cast<std::size_t>(std::find(names.begin(), names.end(), "/Sled/Sled_bod") - names.begin());
    ASSERT_LT(sled, names.size());
    const std::size_t nb = names.size();
    // frame 0 holds the nodes in the model's order (the blocks' at their compiled places; the
    // pelvis flesh's have settled under the pre-stressed start)
    for (const std::string& block : {kThoraxBlock, kPelvisBlock})
        for (int node : part_nodes(r.model, block))
            for (std::size_t k = 0; k < 3; ++k) {
                const std::size_t i = 3 * static_cast<std::size_t>(node) + k;
                ASSERT_NEAR(xyz[i], r.model.fe.x0[i], 1e-9) << "frame 0 is not the model's nodes";
            }
    for (const std::string& block : {kThoraxBlock, kPelvisBlock}) {
        double crush = 0;
        for (std::size_t f = 0; f < frames; ++f) {
            const double sled_dy = body[(f * nb + sled) * 3 + 1] - body[sled * 3 + 1];
            for (int node : part_nodes(r.model, block)) {
                const std::size_t k = static_cast<std::size_t>(node);
                crush = std::max(crush, (xyz[(f * n + k) * 3 + 1] - xyz[k * 3 + 1]) - sled_dy);
            }
        }
        std::printf("%s: deepest crush %.1f mm of %.0f\n", block.c_str(), crush * 1e3, kDepth * 1e3);
        occ_test::record(test, block + ": deepest crush / depth", crush / kDepth, 1.0, "-");
        EXPECT_GT(crush, 0.001) << block;
        EXPECT_LT(crush, kDepth) << block;
    }
}

// A heavy sled is a prescribed motion: 32767 kg against the dummy's 83 kg loses 0.3 % of its
// speed carrying the whole dummy along, so the dummy must end moving with it: the pelvis and the
// T12 (the regulation's lower spine) end between 0.9 and 1.5 times the initial 10.2 m/s.
// - 0.9: a rigid impactor of mass M leaves a dummy of mass m at v0 M / (M + m) at the most
//   (both at one speed); 0.9 v0 needs M > 9 m = 750 kg, the EBS' 720 kg that the thesis found
//   the threshold above which the dummy's response stops changing (figure 6.1). The contacts
//   only push, so a part still slower than the sled is still pressed by its block: by kEnd the
//   blocks have carried both up (the pelvis by 20 ms, the T12 by 28 ms in the deck's run).
// - 1.5: a part ends faster than the sled by what the crushed foams give back as they unload
//   (the sled frame's restitution e: v = v0 (1 + e)); their hysteresis (HYS_MODEL 2, unloading
//   along the stiffer of the initial and the densified slope) returns the elastic part
//   sigma^2 / (2 E_u) of their crush work: 7 % for the urethane at 78 % crush, 22 % for the
//   polypropylene at 75 %, less for the arm foam and the flesh; e^2 <= 25 % gives e <= 0.5.
// The impactor's speed loss says the same of the dummy as a whole: its effective mass
// M dv / (v0 - dv) (as if both ended at one speed) lies between the struck parts' 25 kg (the LGI
// test's bound) and the whole dummy's 83.2 kg times the 1.5 above.
void dummy_ends_at_the_sleds_speed(const SledRun& r, const std::string& test) {
    for (const char* out : {"Pelvis_vel", "T12_vel"}) {
        const double v = -r.file->component(out, "Y").back(), ratio = v / r.speed;
        std::printf("%s at %.0f ms: %.3f m/s, %.3f x the sled's initial speed\n", out, kEnd * 1e3, v, ratio);
        occ_test::record(test, std::string(out) + " at the end / the sled's initial speed: outside 0.9 to 1.5 by (<= 0 inside)",
                         std::max(0.9 - ratio, ratio - 1.5), 0, "-");
        EXPECT_GT(ratio, 0.9) << out;
        EXPECT_LT(ratio, 1.5) << out;
    }
    const std::vector<double> v = r.file->component("Sled_vel", "Y");
    const double dv = v.back() - v.front(), m_eff = r.mass * dv / (r.speed - dv);
    std::printf("sled speed loss %.4f m/s: dummy effective mass %.1f kg\n", dv, m_eff);
    occ_test::record(test, "dummy effective mass from the sled's speed loss, kg", m_eff, 83.2 * 1.5, "kg");
    EXPECT_GT(m_eff, 25.0);
    EXPECT_LT(m_eff, 83.2 * 1.5);
}

}  // namespace

// One run of the deck to kEnd (the run costs about a minute; CTest runs every TEST in a process
// of its own), six groups of checks.
TEST(DotsidSled, PlausibleWhateverTheCalibration) {
    const SledRun& r = sled_run();
    ASSERT_TRUE(r.result.completed) << r.result.message;
    const std::string test = occ_test::current_test();
    EXPECT_NEAR(r.mass, 32767, 1e-6);
    // the initial speed (INITIAL.JOINT_VEL; the free foam nodes with it)
    EXPECT_NEAR(r.speed, 10.2, 1e-9);
    {
        SCOPED_TRACE("momentum");
        sled_loses_the_blocks_impulse(r, test);
    }
    {
        SCOPED_TRACE("energy");
        energy_balances_on_the_sleds_work(r, test);
    }
    std::map<std::string, std::size_t> on;
    {
        SCOPED_TRACE("onsets");
        on = contacts_start_when_the_geometry_closes(r, test);
    }
    {
        SCOPED_TRACE("order of events");
        events_in_their_order(r, test, on);
    }
    {
        SCOPED_TRACE("crush");
        blocks_crush_within_their_depth(r, test);
    }
    {
        SCOPED_TRACE("final speed");
        dummy_ends_at_the_sleds_speed(r, test);
    }
}
