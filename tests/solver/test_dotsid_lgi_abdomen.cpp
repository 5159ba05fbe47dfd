// The hybrid DoTSID's abdominal insert (decks/dotsid/dotsid_dummy.xml, docs/dotsid.md 9.6) and
// the LGI decks that strike it (decks/lgi/lgi_00_100_00.xml, lgi_00_00_50.xml; docs/dotsid.md
// 14): what must hold whatever the calibration. The insert weighs the table's row and is no
// segment's; it settles on the pelvis without falling through it; the impactor loses exactly its
// plates' contact impulse and the energy balance closes; each plate's load starts when the gap
// and the speed say it must; in 00/100/00 the abdomen plate's load comes first; the insert stays
// in its cavity; the probe's speed change gives an effective mass the struck parts can account for.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

namespace fs = std::filesystem;
using namespace occ;
using occ::solver::Vec3;
using occ::solver::Mat3;
using occ::solver::testing::onset;
using occ::solver::testing::trapezoid;

namespace {

const std::string kLgiDir = std::string(OCC_SOURCE_DIR) + "/decks/lgi/";
constexpr double kAbdMass = 1.455;       // kg, dotsid-data.md section 1 (thesis 2.2.2)
constexpr double kLumbarR = 0.038;       // m, ABD_LUMBAR_R
constexpr double kPelvisTop = 0.100;     // m above the H-point: PelvisTop_srf

solver::Model compile_deck(const std::string& path) {
    parser::Deck deck = parser::read_deck(path);
    parser::DeckIndex ix(deck);
    return solver::compile(ix);
}

int body_index(const solver::Model& m, const std::string& name) {
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
        if (m.bodies[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no body " << name;
    return 0;
}

// The nodes of one part (indices into the model's node arrays), each once.
std::vector<int> part_nodes(const solver::Model& m, const std::string& part) {
    std::vector<int> out;
    for (const auto& b : m.fe.blocks)
        if (m.fe.parts[static_cast<std::size_t>(b.part)].name == part) out.insert(out.end(), b.nodes.begin(), b.nodes.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

double part_thickness(const solver::Model& m, const std::string& part) {
    for (const auto& p : m.fe.parts)
        if (p.name == part) return m.fe.properties[static_cast<std::size_t>(p.property)].thickness;
    ADD_FAILURE() << "no part " << part;
    return 0;
}

double extent(const solver::Model& m, const std::string& part, int axis, bool lowest) {
    double v = lowest ? 1e9 : -1e9;
    for (int n : part_nodes(m, part)) {
        const double x = m.fe.x0[3 * static_cast<std::size_t>(n) + static_cast<std::size_t>(axis)];
        v = lowest ? std::min(v, x) : std::max(v, x);
    }
    return v;
}

struct LgiRun {
    std::string deck;
    solver::Model model;
    solver::RunResult result;
    std::unique_ptr<output::RunFile> file;
    fs::path out;
    double mass = 0, speed = 0, cpu = 0;
    ~LgiRun() {
        file.reset();
        std::error_code ec;
        fs::remove(out, ec);
    }
};

// One run of a deck to `end`, its outputs at every multibody step (the momentum check integrates
// the contact forces, and the deck's 0.1 ms would sample a first touch's two-cycle spike as if it
// lasted 0.1 ms).
std::unique_ptr<LgiRun> run(const std::string& deck, double end) {
    auto r = std::make_unique<LgiRun>();
    r->deck = deck;
    r->model = compile_deck(kLgiDir + deck);
    r->model.control.output_step = r->model.control.time_step;
    for (const auto& b : r->model.bodies)
        if (b.name.rfind("/LGI/", 0) == 0) r->mass += b.mass;
    r->out = fs::temp_directory_path() / ("occ_lgi_abd_" + deck + "_" + std::to_string(::getpid()) + ".h5");
    const auto t0 = std::clock();
    {
        output::RunWriter w(r->out.string(), output::RunInfo{kLgiDir + deck, "0"});
        solver::RunOptions o;
        o.end_time = end;
        r->result = solver::simulate(r->model, w, o);
    }
    r->cpu = double(std::clock() - t0) / CLOCKS_PER_SEC;
    r->file = std::make_unique<output::RunFile>(r->out.string());
    r->speed = -r->file->component("Probe_vel", "Y").front();
    return r;
}

// Energy: the balance error within 0.5 % of the impact energy (the coupling's one-step lag and the
// contacts' order-h work, as the 50/00/00 test); neither the hourglass control nor the contacts
// give back more than 0.1 % of it beyond what they took.
void energy_balances(const LgiRun& r, const std::string& t) {
    const double E0 = 0.5 * r.mass * r.speed * r.speed;
    double worst = 0, hg = 0, contact = 0;
    for (double b : r.file->energy("balance_error")) worst = std::max(worst, std::abs(b));
    for (double h : r.file->energy("hourglass")) hg = std::min(hg, h);
    for (double c : r.file->energy("contact")) contact = std::min(contact, c);
    occ_test::record(t, r.deck + ": energy balance error / impact energy", worst / E0, 5e-3, "relative");
    occ_test::record(t, r.deck + ": -(lowest contact energy) / impact energy", -contact / E0, 1e-3, "relative");
    EXPECT_LT(worst, 5e-3 * E0) << r.deck;
    EXPECT_GT(hg, -1e-3 * E0) << r.deck;
    EXPECT_GT(contact, -1e-3 * E0) << r.deck;
}

// Momentum: the impactor (probe and plates, rigid along y) loses exactly the impulse of its three
// plates' contacts, to 1 % (outputs at every step, the trapezoidal rule).
double impactor_loses_the_plates_impulse(const LgiRun& r, const std::string& t) {
    const std::vector<double> time = r.file->time(), v = r.file->component("Probe_vel", "Y");
    double impulse = 0;
    for (const char* c : {"ThoraxPlate_contact", "AbdomenPlate_contact", "PelvisPlate_contact"})
        impulse += trapezoid(time, r.file->component(c, "Y"));
    const double dp = r.mass * (v.back() - v.front());
    EXPECT_GT(dp, 1.0) << r.deck << ": the impactor did not slow";
    const double err = std::abs(dp + impulse) / dp;
    occ_test::record(t, r.deck + ": impactor momentum change vs plates' contact impulse", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << r.deck << " dp " << dp << " impulse " << impulse;
    return dp;
}

// The probe's travel (m, negative: along -y) up to time t1.
double travel_until(const LgiRun& r, double t1) {
    const std::vector<double> t = r.file->time(), v = r.file->component("Probe_vel", "Y");
    double s = 0;
    for (std::size_t i = 1; i < t.size() && t[i] <= t1 + 1e-12; ++i) s += 0.5 * (t[i] - t[i - 1]) * (v[i] + v[i - 1]);
    return s;
}

// The lateral (y) travel of a body point output up to time t1.
double moved_until(const LgiRun& r, const std::string& output, double t1) {
    const std::vector<double> t = r.file->time(), y = r.file->component(output, "Y");
    std::size_t i = 0;
    while (i + 1 < t.size() && t[i + 1] <= t1 + 1e-12) ++i;
    return y[i] - y.front();
}

// A plate's load (its first sample above 1 N) starts when the probe's travel less the struck face's own
// travel has closed the gap between the plate's contact face (its 1 mm membrane's front: 0.5 mm
// ahead of its nodes) and the struck face (a shell's or membrane's by half its thickness, a
// solid's on its nodes): to `tol` m. Returns the onset.
double onset_from_geometry(const LgiRun& r, const std::string& t, const std::string& contact, double gap,
                           const std::string& face_output, double tol) {
    // the first sample with a load: a contact's force is exactly zero before it touches, and the
    // first struck nodes bounce ahead of a plate (the penalty's restitution) for a few cycles
    const double on = onset(r.file->time(), r.file->component(contact, "RES"), 1.0, 1);
    EXPECT_LT(on, 1.0) << r.deck << ": " << contact << " never starts";
    if (on > 1.0) return on;
    const double closed = -travel_until(r, on) + (face_output.empty() ? 0.0 : moved_until(r, face_output, on));
    occ_test::record(t, r.deck + ": " + contact + " onset, |gap closed - gap|, m", std::abs(closed - gap), tol, "m");
    EXPECT_LT(std::abs(closed - gap), tol) << r.deck << " " << contact << " at " << on << " s: closed " << closed << " of " << gap;
    return on;
}

// Node positions of /kinematics frame k in body b's frame (/kinematics/body_position is the body
// frame's origin, the kernel's body_pos, solver/recorder.cpp).
struct Frames {
    std::vector<double> nodes, com, quat;
    std::size_t n_nodes = 0, n_bodies = 0, frames = 0;
    explicit Frames(const output::RunFile& f) {
        nodes = f.read_doubles("/kinematics/node_coordinates");
        com = f.read_doubles("/kinematics/body_position");
        quat = f.read_doubles("/kinematics/body_orientation");
        frames = f.kinematics_time().size();
        n_nodes = nodes.size() / 3 / frames;
        n_bodies = com.size() / 3 / frames;
    }
    Vec3 in_body(const solver::Model& m, int b, std::size_t k, int n) const {
        const std::size_t q = 4 * (k * n_bodies + static_cast<std::size_t>(b));
        const Eigen::Quaterniond rot(quat[q], quat[q + 1], quat[q + 2], quat[q + 3]);
        const Mat3 R = rot.normalized().toRotationMatrix();
        const std::size_t c = 3 * (k * n_bodies + static_cast<std::size_t>(b)), x = 3 * (k * n_nodes + static_cast<std::size_t>(n));
        const Vec3 cg(com[c], com[c + 1], com[c + 2]), p(nodes[x], nodes[x + 1], nodes[x + 2]);
        (void)m;
        return R.transpose() * (p - cg);
    }
};

// The insert stays in its cavity: at every kinematics frame (1 ms) no node of its skin lies more
// than `bound` below the pelvis' top (pelvis frame), above the thoracic spine's bottom (thorax
// frame) or inside the lumbar column (the hole's walls against either lumbar body's axis, over
// the body's 64 mm); and its centre of mass stays over the pelvis' plan (x -0.150 .. 0.110,
// |y| < 0.180 in the pelvis frame; PelvisTop_srf reaches beyond it). The right side is open: no jacket (docs/dotsid.md
// 9.6), so the side the plate does not strike is not bounded node by node; its largest overhang
// beyond the pelvis' side is recorded (and bounded by the insert's half width: it does not leave).
void insert_stays_in_its_cavity(const LgiRun& r, const std::string& t, double bound) {
    const solver::Model& m = r.model;
    ASSERT_EQ(r.file->n_nodes(), m.fe.node_ids.size());
    const Frames f(*r.file);
    const int pelvis = body_index(m, "/DoTSID/Pelvis_bod"), thorax = body_index(m, "/DoTSID/Thorax_bod"),
              low = body_index(m, "/DoTSID/Lumbar_low_bod"), up = body_index(m, "/DoTSID/Lumbar_up_bod");
    const std::vector<int> skin = part_nodes(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt");
    std::vector<int> all = part_nodes(m, "/DoTSID/Abdomen_fem/AbdomenFoam_prt");
    all.insert(all.end(), skin.begin(), skin.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    const double half = 0.5 * part_thickness(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt");
    double below = 0, above = 0, inside = 0, off = -1e9, overhang = 0;
    for (std::size_t k = 0; k < f.frames; ++k) {
        Vec3 c = Vec3::Zero();
        double mass = 0;
        for (int n : all) {
            const double mn = m.fe.mass[static_cast<std::size_t>(n)];
            c += mn * f.in_body(m, pelvis, k, n), mass += mn;
        }
        c /= mass;
        off = std::max({off, std::abs(c.y()) - 0.180, c.x() - 0.110, -0.150 - c.x()});
        for (int n : skin) {
            const Vec3 p = f.in_body(m, pelvis, k, n);
            overhang = std::max(overhang, std::abs(p.y()) + half - 0.181);
            below = std::max(below, kPelvisTop - (p.z() - half));
            above = std::max(above, f.in_body(m, thorax, k, n).z() + half);
            // the column: each lumbar body's axis from its origin to its joint, about 64 mm
            for (int b : {low, up}) {
                const Vec3 q = f.in_body(m, b, k, n);
                if (q.z() < 0 || q.z() > 0.0643) continue;
                inside = std::max(inside, kLumbarR - (std::hypot(q.x(), q.y()) - half));
            }
        }
    }
    occ_test::record(t, r.deck + ": insert skin below the pelvis top, m", below, bound, "m");
    occ_test::record(t, r.deck + ": insert skin above the thorax bottom, m", above, bound, "m");
    occ_test::record(t, r.deck + ": insert skin inside the lumbar column, m", inside, bound, "m");
    occ_test::record(t, r.deck + ": insert centre of mass beyond the pelvis' top (negative: over it), m", off, 0, "m");
    occ_test::record(t, r.deck + ": insert skin beyond the pelvis skin's side (open: no jacket; bound its own half width), m",
                     overhang, 0.1695, "m");
    EXPECT_LT(below, bound) << r.deck;
    EXPECT_LT(above, bound) << r.deck;
    EXPECT_LT(inside, bound) << r.deck;
    EXPECT_LT(off, 0.0) << r.deck;
    EXPECT_LT(overhang, 0.1695) << r.deck;
}

}  // namespace

// The insert is free FE (supported on nothing, no segment's: the compensation leaves it alone) and
// weighs the table's 1.455 kg (to 3 digits); it starts on the pelvis' top (its skin's face 0.5 mm
// above it less half its thickness: not into it) and under the thorax's bottom; the pre-stressed
// start settles it onto the pelvis without letting it fall (the run tests below: its centre of mass
// sinks by less than 0.4 mm: its weight, 14 N over the 0.055 m^2 of its bottom, compresses 103 mm of
// foam of 0.2 MPa by 0.13 mm; the penalty's spring adds less).
TEST(DotsidAbdomen, FreeInsertWeighsItsRowAndRestsOnThePelvis) {
    const solver::Model m = compile_deck(kLgiDir + "lgi_00_100_00.xml");
    const std::string t = occ_test::current_test();
    const std::vector<int> foam = part_nodes(m, "/DoTSID/Abdomen_fem/AbdomenFoam_prt"),
                           skin = part_nodes(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt");
    ASSERT_FALSE(foam.empty());
    double mass = 0;
    int supported = 0;
    for (int n : foam) mass += m.fe.mass[static_cast<std::size_t>(n)], supported += m.fe.node_supported[static_cast<std::size_t>(n)];
    for (int n : skin)
        if (!std::binary_search(foam.begin(), foam.end(), n)) mass += m.fe.mass[static_cast<std::size_t>(n)];
    for (int n : skin) supported += m.fe.node_supported[static_cast<std::size_t>(n)];
    EXPECT_EQ(supported, 0);
    occ_test::record(t, "insert's FE mass vs the table's 1.455 kg", std::abs(mass - kAbdMass) / kAbdMass, 5e-4, "relative");
    EXPECT_NEAR(mass, kAbdMass, 5e-4 * kAbdMass);
    // no body's compensation counts it: the pelvis and the thoracic spine carry what they did
    const solver::Model mb = compile_deck(std::string(OCC_SOURCE_DIR) + "/decks/lgi/lgi_50_00_00.xml");
    for (const char* name : {"/DoTSID/Pelvis_bod", "/DoTSID/Thorax_bod", "/DoTSID/Lumbar_low_bod", "/DoTSID/Lumbar_up_bod"}) {
        const auto& b = m.bodies[static_cast<std::size_t>(body_index(m, name))];
        const auto& b0 = mb.bodies[static_cast<std::size_t>(body_index(mb, name))];
        EXPECT_EQ(b.mass, b0.mass) << name;
    }
    // placed with the pelvis: the skin's nodes 0.5 mm above the pelvis' top (0.186 above the seat),
    // its outer side 0.1695 (the face at 0.1695 + half the skin)
    const double half = 0.5 * part_thickness(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt");
    EXPECT_NEAR(extent(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt", 2, true), 0.086 + 0.1005, 1e-12);
    EXPECT_NEAR(extent(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt", 1, false), 0.1695, 1e-12);
    EXPECT_GT(half, 0.0003);
    EXPECT_LT(half, 0.0005);   // the skin's face clear of the pelvis' top: no initial penetration
}

namespace {

// The pre-stressed start: the insert's centre of mass at TIME_START (kinematics frame 0) against
// its mesh position. Resting, it sinks by its foam's strain under its weight, 0.13 mm; unsupported,
// it would fall at the settling's terminal speed g / alpha (alpha = 20 / 50 ms, the settling's
// mass-proportional damping: 25 mm/s), 1.2 mm over the 50 ms; the bound, 0.4 mm, lies between.
void settles_without_falling(const LgiRun& r, const std::string& t) {
    const solver::Model& m = r.model;
    const Frames f(*r.file);
    const int pelvis = body_index(m, "/DoTSID/Pelvis_bod");
    const std::vector<int> foam = part_nodes(m, "/DoTSID/Abdomen_fem/AbdomenFoam_prt");
    double mass = 0, z0 = 0, z1 = 0;
    for (int n : foam) {
        const double mn = m.fe.mass[static_cast<std::size_t>(n)];
        mass += mn;
        z0 += mn * m.fe.x0[3 * static_cast<std::size_t>(n) + 2];
        z1 += mn * (f.in_body(m, pelvis, 0, n).z() + 0.086);   // the pelvis frame is the H-point's, 0.086 above the seat
    }
    const double sink = (z0 - z1) / mass;
    occ_test::record(t, r.deck + ": insert's sink during the pre-stressed start, m", sink, 4e-4, "m");
    EXPECT_GT(sink, 0.0) << "the insert did not settle onto the pelvis";
    EXPECT_LT(sink, 4e-4);
}

}  // namespace

// LGI 00/100/00 (test 14), 6.2 m/s, 36.42 kg, to 30 ms (the thorax and pelvis plates' loads have
// started by then): energy, momentum, onsets, the abdomen first, the insert retained and settled,
// the effective mass.
TEST(DotsidAbdomen, Lgi_00_100_00_AbdomenLeadsAndTheInsertStaysInPlace) {
    const auto r = run("lgi_00_100_00.xml", 0.030);
    ASSERT_TRUE(r->result.completed) << r->result.message;
    const std::string t = occ_test::current_test();
    occ_test::record(t, "CPU of the 30 ms run, s", r->cpu, 60, "s");
    EXPECT_NEAR(r->mass, 36.42, 1e-9);
    EXPECT_NEAR(r->speed, 6.2, 1e-9);
    energy_balances(*r, t);
    const double dp = impactor_loses_the_plates_impulse(*r, t);
    const solver::Model& m = r->model;
    // Gaps from the compiled model: each plate's nodes less 0.5 mm (its membrane's front), the
    // insert's skin nodes plus half the skin, the arm foam's nodes (a solid), the pelvis skin's
    // nodes plus 1 mm (half its 2 mm).
    const double abd_face = extent(m, "/LGI/AbdomenPlate_fem/Face_prt", 1, true) - 0.0005,
                 thx_face = extent(m, "/LGI/ThoraxPlate_fem/Face_prt", 1, true) - 0.0005,
                 pel_face = extent(m, "/LGI/PelvisPlate_fem/Face_prt", 1, true) - 0.0005;
    const double abd_gap = abd_face - (extent(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt", 1, false) +
                                       0.5 * part_thickness(m, "/DoTSID/Abdomen_fem/AbdomenSkin_prt")),
                 thx_gap = thx_face - extent(m, "/DoTSID/ArmFoam_L_fem/ArmFoam_prt", 1, false),
                 pel_gap = pel_face - (extent(m, "/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt", 1, false) + 0.001);
    // the stagger: the abdomen plate 100 mm ahead of the other two
    EXPECT_NEAR(thx_face - abd_face, 0.100, 1e-9);
    EXPECT_NEAR(pel_face - abd_face, 0.100, 1e-9);
    // The first touch: nothing has moved, the tolerance is the onset's resolution (3 samples of
    // 10 us held above 1 N: 0.19 mm of travel at 6.2 m/s) and a cycle's penalty build-up, 0.3 mm.
    const double abd_on = onset_from_geometry(*r, t, "AbdomenPlate_contact", abd_gap, "", 3e-4);
    // The others after the dummy has started moving: their struck faces' own travel (a point of the
    // thorax at the arm foam's face, of the pelvis at its skin's side) is taken off, to 2 mm (a face
    // is not a rigid point: the foam and flesh deform under their parts' inertia and the bench).
    const double thx_on = onset_from_geometry(*r, t, "ThoraxPlate_contact", thx_gap, "ArmFoamFace_pos", 0.002);
    const double pel_on = onset_from_geometry(*r, t, "PelvisPlate_contact", pel_gap, "PelvisSide_pos", 0.002);
    // The abdomen plate's load rises first (the test's point: abdominal entry), then the thorax's,
    // then the pelvis'; and it reaches 100 N before either of the others does.
    EXPECT_LT(abd_on, thx_on);
    EXPECT_LT(thx_on, pel_on);
    const std::vector<double> time = r->file->time();
    const double abd100 = onset(time, r->file->component("AbdomenPlate_contact", "RES"), 100.0),
                 thx100 = onset(time, r->file->component("ThoraxPlate_contact", "RES"), 100.0),
                 pel100 = onset(time, r->file->component("PelvisPlate_contact", "RES"), 100.0);
    occ_test::record(t, "abdomen plate's 100 N less the thorax plate's (abdomen first: negative), s", abd100 - thx100, 0, "s");
    EXPECT_LT(abd100, thx100);
    EXPECT_LT(abd100, pel100);
    // The insert: settled without falling, retained by its cavity. The bound, 5 mm: a quarter of
    // its 20 mm cells, more than the penalty springs' depth under the loads they carry (k = 0.25 m /
    // dt^2 per node) and far less than an escape (the hole's wall is 3 mm from the column: 5 mm
    // into it is the wall through the column's skin; the cavity is 103 mm high).
    {
        SCOPED_TRACE("settling");
        settles_without_falling(*r, t);
    }
    {
        SCOPED_TRACE("retention");
        insert_stays_in_its_cavity(*r, t, 0.005);
    }
    // Effective mass: the impactor's speed change as if it and the dummy ended at one speed. By 30
    // ms it has pushed the insert and, through it and the arm foam, the thorax and pelvis: more than
    // the insert and the struck left ribs and arm (1.455 + 11.03 + 0.15 kg), less than the whole
    // dummy (84.61 kg with the insert).
    const double v1 = r->speed - dp / r->mass, m_eff = r->mass * (r->speed - v1) / v1;
    occ_test::record(t, "00/100/00: dummy effective mass at 30 ms, kg", m_eff, 84.61, "kg");
    EXPECT_GT(m_eff, kAbdMass + 11.03 + 0.15);
    EXPECT_LT(m_eff, 84.61);
}

// LGI 00/00/50 (test 15), 6.4 m/s, 35.95 kg, to 30 ms: energy, momentum, the thorax plate first
// (the model's arm foam stands 85 mm outside the pelvis skin, more than the pelvis plate's 50 mm
// lead), then the pelvis plate after 37 mm of travel; the abdomen plate, 98 mm behind, after the
// pelvis'; the insert retained.
TEST(DotsidAbdomen, Lgi_00_00_50_MomentumEnergyOnsetsAndRetention) {
    const auto r = run("lgi_00_00_50.xml", 0.030);
    ASSERT_TRUE(r->result.completed) << r->result.message;
    const std::string t = occ_test::current_test();
    occ_test::record(t, "CPU of the 30 ms run, s", r->cpu, 60, "s");
    EXPECT_NEAR(r->mass, 35.95, 1e-9);
    EXPECT_NEAR(r->speed, 6.4, 1e-9);
    energy_balances(*r, t);
    impactor_loses_the_plates_impulse(*r, t);
    const solver::Model& m = r->model;
    const double thx_face = extent(m, "/LGI/ThoraxPlate_fem/Face_prt", 1, true) - 0.0005,
                 pel_face = extent(m, "/LGI/PelvisPlate_fem/Face_prt", 1, true) - 0.0005;
    EXPECT_NEAR(thx_face - pel_face, 0.050, 1e-9);
    const double thx_gap = thx_face - extent(m, "/DoTSID/ArmFoam_L_fem/ArmFoam_prt", 1, false),
                 pel_gap = pel_face - (extent(m, "/DoTSID/Pelvis_fem/PelvisOutsideSkin_prt", 1, false) + 0.001);
    const double thx_on = onset_from_geometry(*r, t, "ThoraxPlate_contact", thx_gap, "", 3e-4);
    const double pel_on = onset_from_geometry(*r, t, "PelvisPlate_contact", pel_gap, "PelvisSide_pos", 0.002);
    EXPECT_LT(thx_on, pel_on);
    const double abd_on = onset(r->file->time(), r->file->component("AbdomenPlate_contact", "RES"), 1.0);
    EXPECT_LT(pel_on, abd_on);
    insert_stays_in_its_cavity(*r, t, 0.005);
}
