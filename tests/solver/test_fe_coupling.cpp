// The hybrid model's coupling: FE nodes supported on bodies (mass on the body, forces both
// ways, total mass and momentum conserved), inertia compensation, subcycling, and the
// deck-level FE checks. Decks are written here from a structured mesh so each test states
// its geometry in one place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/deck.hpp"
#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/compile.hpp"
#include "solver/model/summary.hpp"
#include "solver/simulation.hpp"
#include "solver/hybrid_run.hpp"
#include "support/verification.hpp"

namespace fs = std::filesystem;
using namespace occ::solver;

namespace {

using occ_test::HybridRun;
using occ_test::TempDeck;

struct Bar {
    int nx = 6, ny = 1, nz = 1;
    double lx = 0.3, ly = 0.05, lz = 0.05;
    double density = 1000, E = 2e6, nu = 0.3;
};

// A deck: body "Base" on a FREE joint (initial velocity v0 along x), an ISOLIN bar of
// one-point hexahedra along x whose x = 0 face is supported on it. The bar's free nodes start
// at rest (CONTROL_FE_MODEL INITIAL_MOTION=REST): the base sets it moving through the
// support, the load these tests need the coupling to carry. `extra_body` goes into
// BODY.RIGID (COMPENSATE ...), `fe_control` into FE_MODEL.
std::string bar_deck(const Bar& b, double v0, double h, double t_end, const std::string& extra_body = "",
                     const std::string& fe_control = "", double base_mass = 2.0, const std::string& support_nodes = "",
                     const std::string& base_inertia = "0.002 0.002 0.002") {
    const fe::BoxMesh mesh = fe::box_mesh(b.nx, b.ny, b.nz, {b.lx, b.ly, b.lz}, {0, -b.ly / 2, -b.lz / 2});
    std::ostringstream o;
    o.precision(17);
    o << "<MADYMO RELEASE=\"R2021\">\n"
      << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"" << h << "\" INT_MTH=\"EULER\"/>\n"
      << "  <CONTROL_OUTPUT TIME_STEP=\"" << std::max(h, t_end / 100) << "\"/>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n"
      << "    <BODY.RIGID ID=\"1\" NAME=\"Base\" MASS=\"" << base_mass
      << "\" CENTRE_OF_GRAVITY=\"0 0 0\" INERTIA=\"" << base_inertia << " 0 0 0\" " << extra_body << "/>\n"
      << "    <JOINT.FREE ID=\"1\" NAME=\"Base_jnt\"><CRDSYS_OBJECT_2.MB BODY=\"Base\"/></JOINT.FREE>\n"
      << "    <INITIAL.JOINT_VEL JOINT=\"Base_jnt\" V1=\"" << v0 << "\" V3=\"" << 0.3 * v0 << "\"/>\n"
      << "    <FE_MODEL ID=\"1\" NAME=\"Bar\">\n"
      << "      <CONTROL_FE_MODEL INITIAL_MOTION=\"REST\"/>\n" << fe_control;
    o << occ_test::box_tables(mesh);
    o << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Rubber\" DENSITY=\"" << b.density << "\" E=\"" << b.E << "\" NU=\"" << b.nu
      << "\"/>\n"
      << "      <PROPERTY.SOLID8 ID=\"1\" NAME=\"Solid\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Bar_prt\" MATERIAL=\"Rubber\" PROPERTY=\"Solid\"/>\n";
    // The x = 0 face.
    std::string nodes = support_nodes;
    if (nodes.empty())
        for (int k = 0; k <= b.nz; ++k)
            for (int j = 0; j <= b.ny; ++j) nodes += (nodes.empty() ? "" : " ") + std::to_string(mesh.node(0, j, k) + 1);
    o << "      <SUPPORT NAME=\"Root\" BODY=\"Base\" NODE_LIST=\"" << nodes << "\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n</MADYMO>\n";
    return o.str();
}


double bar_mass(const Bar& b) { return b.density * b.lx * b.ly * b.lz; }

// Momentum of the whole hybrid model: bodies (their mass includes the supported nodes) and
// the free FE nodes.
Vec3 total_momentum(const Model& m, const mb::MbState& mb, const fe::FeState& fe) {
    Vec3 p = Vec3::Zero();
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
        const Vec3 r = mb.body_rot[b] * m.bodies[b].com;
        p += m.bodies[b].mass * (mb.body_vel[b] + mb.body_omega[b].cross(r));
    }
    for (std::size_t n = 0; n < m.fe.node_ids.size(); ++n)
        if (!fe.prescribed[n]) p += m.fe.mass[n] * Vec3(fe.v[3 * n], fe.v[3 * n + 1], fe.v[3 * n + 2]);
    return p;
}


}  // namespace

// The supported nodes' mass is the body's: total mass = body + bar, and the body's centre
// of gravity moves towards the supported face (exact sums of the lumped masses).
TEST(FeCoupling, SupportedNodeMassActsOnTheBody) {
    const Bar b;
    TempDeck d(bar_deck(b, 0, 1e-5, 1e-3));
    const Model m = compile_file(d.path);
    double fe_total = 0;
    for (double x : m.fe.mass) fe_total += x;
    EXPECT_NEAR(fe_total, bar_mass(b), 1e-12 * bar_mass(b));
    // One-point hexahedra lump 1/8 of each element's mass per node: the x = 0 face carries
    // half of the first element layer's mass.
    const double face = bar_mass(b) / b.nx / 2;
    const Body& body = m.bodies[0];
    EXPECT_NEAR(body.fe.mass, face, 1e-12);
    EXPECT_NEAR(body.mass, 2.0 + face, 1e-12);
    EXPECT_NEAR(body.com.x(), 0.0, 1e-15);   // the face lies at x = 0, centred in y and z
    // Its inertia about x: the face's four nodes at (y, z) = (+-ly/2, +-lz/2).
    const double ixx = face * (b.ly * b.ly + b.lz * b.lz) / 4;
    EXPECT_NEAR(body.inertia(0, 0), 0.002 + ixx, 1e-15);
    EXPECT_NEAR(m.total_mass(), 2.0 + face, 1e-12);   // bodies only: the free nodes are the FE's
}

// Inertia compensation (thesis 3.3.1): with COMPENSATE=ON the deck's MASS, CENTRE_OF_GRAVITY
// and INERTIA are the segment's, and body + supported FE reproduce them exactly.
TEST(FeCoupling, InertiaCompensationReachesTheTargets) {
    const Bar b;
    // All nodes supported: the whole bar's mass (0.75 kg, centre 0.15 m off) must come off
    // the body; the target inertia (a segment that is long along y and z) leaves a physical
    // remainder.
    std::string all = "1:" + std::to_string((b.nx + 1) * (b.ny + 1) * (b.nz + 1));
    TempDeck d(bar_deck(b, 0, 1e-5, 1e-3, "COMPENSATE=\"ON\"", "", 2.0, all, "0.02 0.05 0.05"));
    const Model m = compile_file(d.path);
    const Body& body = m.bodies[0];
    EXPECT_TRUE(body.compensate);
    EXPECT_NEAR(body.mass, 2.0, 1e-12);                 // the target
    EXPECT_NEAR(body.own.mass, 2.0 - bar_mass(b), 1e-12);
    EXPECT_NEAR(body.com.norm(), 0.0, 1e-15);
    // own + FE about the common centre = target: recombine independently.
    const double M = body.own.mass + body.fe.mass;
    const Vec3 c = (body.own.mass * body.own.com + body.fe.mass * body.fe.com) / M;
    auto shift = [](double mass, const Vec3& r) { return mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()); };
    const Mat3 I = body.own.inertia + shift(body.own.mass, body.own.com - c) + body.fe.inertia + shift(body.fe.mass, body.fe.com - c);
    const double err = (I - Vec3(0.02, 0.05, 0.05).asDiagonal().toDenseMatrix()).norm() / 0.05;
    occ_test::record(occ_test::current_test(), "recombined inertia error", err, 1e-12, "relative");
    EXPECT_LT(err, 1e-12);
    EXPECT_NEAR(c.norm(), 0.0, 1e-15);
    const std::string summary = model_summary(m);
    EXPECT_NE(summary.find("inertia compensation"), std::string::npos) << summary;
    EXPECT_NE(summary.find("/Sys/Base"), std::string::npos);
}

// `check` prints each part's worst element shape (solver/fe/mesh_quality.hpp): the default bar's
// 5 cm cubes are ideal (1 and 1, no warning); one 60 cm x 5 cm x 5 cm element has aspect ratio
// 12, above the threshold of 10, and is named in a warning.
TEST(FeCoupling, CheckPrintsMeshQualityAndWarnsOnBadShapes) {
    const Bar good;
    TempDeck d(bar_deck(good, 0, 1e-5, 1e-3));
    const std::string s = model_summary(compile_file(d.path));
    EXPECT_NE(s.find("mesh quality (worst per part: scaled Jacobian, aspect ratio, element ids)"), std::string::npos) << s;
    EXPECT_NE(s.find("/Sys/Bar/Bar_prt"), std::string::npos) << s;
    EXPECT_EQ(s.find("badly shaped"), std::string::npos) << s;
    Bar long_bar;
    long_bar.nx = 1;
    long_bar.lx = 0.6;
    TempDeck d2(bar_deck(long_bar, 0, 1e-5, 1e-3));
    const std::string s2 = model_summary(compile_file(d2.path));
    EXPECT_NE(s2.find("warning: Bar_prt: element 1 has aspect ratio 12 (above 10: badly shaped)"), std::string::npos) << s2;
}

// A partly supported part belongs to its body's segment (a flesh on its bone, thesis 3.3.1):
// with COMPENSATE=ON its free nodes' mass comes off the body too, so that body + supported
// nodes + the part's free nodes are the segment's MASS, CENTRE_OF_GRAVITY and INERTIA. The
// kernel then moves the body with only the supported nodes: own + fe.
TEST(FeCoupling, CompensationCountsThePartlySupportedPartsFreeNodes) {
    const Bar b;   // the x = 0 face supported (bar_deck's default)
    TempDeck d(bar_deck(b, 0, 1e-5, 1e-3, "COMPENSATE=\"ON\"", "", 2.0, "", "0.02 0.05 0.05"));
    const Model m = compile_file(d.path);
    const Body& body = m.bodies[0];
    const double face = bar_mass(b) / b.nx / 2;
    EXPECT_NEAR(body.fe.mass, face, 1e-12);
    EXPECT_NEAR(body.fe_attached.mass, bar_mass(b) - face, 1e-12);
    EXPECT_NEAR(body.own.mass, 2.0 - bar_mass(b), 1e-12);
    EXPECT_NEAR(body.mass, 2.0 - bar_mass(b) + face, 1e-12);   // what the kernel moves
    // The free nodes' centre: the bar's nodes but the x = 0 face, at their lumped masses.
    MassProperties free_nodes;
    {
        double mx = 0;
        for (std::size_t n = 0; n < m.fe.node_ids.size(); ++n)
            if (m.fe.x0[3 * n] > 1e-12) free_nodes.mass += m.fe.mass[n], mx += m.fe.mass[n] * m.fe.x0[3 * n];
        free_nodes.com = Vec3(mx / free_nodes.mass, 0, 0);
    }
    EXPECT_NEAR(body.fe_attached.com.x(), free_nodes.com.x(), 1e-14);
    // Recombined: the segment.
    const MassProperties seg = combine(combine(body.own, body.fe, +1), body.fe_attached, +1);
    EXPECT_NEAR(seg.mass, 2.0, 1e-12);
    EXPECT_LT(seg.com.norm(), 1e-14);
    const double err = (seg.inertia - Vec3(0.02, 0.05, 0.05).asDiagonal().toDenseMatrix()).norm() / 0.05;
    occ_test::record(occ_test::current_test(), "segment inertia error (body + supported + free nodes)", err, 1e-12, "relative");
    EXPECT_LT(err, 1e-12);
}

// CRDSYS_OBJECT_1.MB in an FE_MODEL: its coordinates are in that frame of that body where the
// body starts (after INITIAL.JOINT_POS): x = p_b + R_b (POS + R_o x_table).
TEST(FeCoupling, FeModelCoordinatesAreGivenInTheirBodysFrame) {
    const Bar b;
    const std::string base = bar_deck(b, 0, 1e-5, 1e-3);
    std::string deck = base;
    const std::string fe_open = "<FE_MODEL ID=\"1\" NAME=\"Bar\">\n";
    deck.replace(deck.find(fe_open), fe_open.size(),
                 "<ORIENTATION.SUCCESSIVE_ROT NAME=\"Mesh_ori\" AXIS_1=\"Z\" R1=\"0.3\" AXIS_2=\"X\" R2=\"-0.2\"/>\n"
                 "    <INITIAL.JOINT_POS JOINT=\"Base_jnt\" D1=\"0.5\" D2=\"-0.2\" D3=\"0.1\" R1=\"0.4\" R2=\"0.1\" R3=\"-0.7\"/>\n" +
                     fe_open + "      <CRDSYS_OBJECT_1.MB BODY=\"Base\" POS=\"0.01 0.02 -0.03\" ORIENT=\"Mesh_ori\"/>\n");
    const Model m0 = [&] {   // (one TempDeck at a time: they share a path)
        TempDeck plain(base);
        return compile_file(plain.path);
    }();
    TempDeck placed(deck);
    const Model m = compile_file(placed.path);
    mb::MbState st;
    mb::init(m, st);
    const Mat3 Ro = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitX())).toRotationMatrix();
    double worst = 0;
    for (std::size_t n = 0; n < m.fe.node_ids.size(); ++n) {
        const Vec3 local(m0.fe.x0[3 * n], m0.fe.x0[3 * n + 1], m0.fe.x0[3 * n + 2]);
        const Vec3 want = st.body_pos[0] + st.body_rot[0] * (Vec3(0.01, 0.02, -0.03) + Ro * local);
        worst = std::max(worst, (Vec3(m.fe.x0[3 * n], m.fe.x0[3 * n + 1], m.fe.x0[3 * n + 2]) - want).norm());
    }
    EXPECT_LT(worst, 1e-15);
    EXPECT_LT((st.body_pos[0] - Vec3(0.5, -0.2, 0.1)).norm(), 1e-15);   // the body did move (FREE: D1..D3 along x, y, z)
    // The supports hold the nodes where they are: their local positions are the table's, turned.
    const fe::Support& sup = m.fe.supports[0];
    const auto n0 = static_cast<std::size_t>(sup.nodes[0]);
    const Vec3 first_local = Vec3(0.01, 0.02, -0.03) + Ro * Vec3(m0.fe.x0[3 * n0], m0.fe.x0[3 * n0 + 1], m0.fe.x0[3 * n0 + 2]);
    EXPECT_LT((sup.local[0] - first_local).norm(), 1e-14);
}

TEST(FeCoupling, BodyLighterThanItsFeCannotBeCompensated) {
    const Bar b;   // the bar weighs 0.75 kg
    std::string all = "1:" + std::to_string((b.nx + 1) * (b.ny + 1) * (b.nz + 1));
    TempDeck d(bar_deck(b, 0, 1e-5, 1e-3, "COMPENSATE=\"ON\"", "", 0.5, all));
    try {
        compile_file(d.path);
        FAIL() << "compiled";
    } catch (const occ::UserError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("deck.xml:5"), std::string::npos) << w;
        EXPECT_NE(w.find("BODY.RIGID \"Base\""), std::string::npos) << w;
        EXPECT_NE(w.find("cannot be compensated"), std::string::npos) << w;
    }
}

// A free body dragging an elastic bar by one end (no gravity): the bar is set swinging, the
// body is pulled back; the momentum of the whole model stays that of the start. The
// coupling hands the bodies each cycle's reaction one multibody step late, so the defect at
// any time is bounded by h times the current support force; relative to m v0 that is below
// 1e-3 here (the bar's force ~ k u, u ~ v0 / omega), and it is measured, not assumed.
TEST(FeCoupling, HybridModelConservesMomentum) {
    const Bar b;
    const double v0 = 1.0, h = 2e-5;
    TempDeck d(bar_deck(b, v0, h, 0.02));
    HybridRun r(d.path);
    const Vec3 p0 = total_momentum(r.model, r.mb, r.fe);
    const double M = r.model.bodies[0].mass + bar_mass(b) - r.model.bodies[0].fe.mass;
    EXPECT_NEAR(p0.x(), r.model.bodies[0].mass * v0, 1e-12);
    double worst = 0, lag_bound = 0;
    const int steps = static_cast<int>(std::lround(0.02 / h));
    std::vector<double> first;   // a(first): the first average the bodies took
    for (int i = 0; i < steps; ++i) {
        r.step();
        if (first.empty() && r.c.have_prev) first = r.c.reaction_prev;
        const Vec3 p = total_momentum(r.model, r.mb, r.fe);
        // The bodies still owe h a(pending) (summed this step, applied next), and got
        // h (a(last) - a(first)) / 2 more than the nodes gave (the extrapolation's telescoped sum).
        Vec3 owed = Vec3::Zero(), extra = Vec3::Zero();
        for (std::size_t n = 0; n < r.model.fe.node_ids.size(); ++n) {
            if (!r.fe.prescribed[n]) continue;
            for (int k = 0; k < 3; ++k) {
                owed[k] += h / r.c.cycles_summed[static_cast<std::size_t>(r.model.fe.node_model[n])] * r.c.reaction_sum[3 * n + k];
                if (!first.empty()) extra[k] += 0.5 * h * (r.c.reaction_prev[3 * n + k] - first[3 * n + k]);
            }
        }
        worst = std::max(worst, (p + owed - extra - p0).norm());
        lag_bound = std::max(lag_bound, owed.norm());
    }
    const double rel = worst / (M * v0);
    occ_test::record(occ_test::current_test(), "momentum defect (with the owed impulse)", rel, 1e-9, "relative");
    EXPECT_LT(rel, 1e-9);
    // The bar really loaded the body: without a support force the test proves nothing.
    EXPECT_GT(lag_bound, 1e-3 * M * v0);
}

// CONTROL_FE_MODEL INITIAL_MOTION=BODY (the default): the free nodes start with the rigid
// motion of the body that carries their model (here the one body the bar is supported on),
// after the pre-stressed start too. The base translates and spins (v0 along x, 0.3 v0 along
// z, 10 rad/s about z, so that omega x r is 3 m/s at the tip, three times v0): every free
// node starts at v + omega x r to round-off, and the bar then stores only what the spin's
// centripetal load does. Statically U = A rho^2 omega^4 L^5 / (15 E) (the bar from the spin
// axis, sigma(x) = rho omega^2 (L^2 - x^2) / 2), 2.0e-3 J: an upper bound, since base and
// bar turn about their common centre of gravity, 41 mm out along the bar; suddenly applied
// (the bar starts unstressed) at most 4 U over the axial mode's period; bound 5 U.
// Started at rest (REST) the same bar is struck by its support at up to 3.2 m/s: a sizeable
// share of its kinetic energy goes into strain, the contrast that shows the test can fail.
TEST(FeCoupling, FreeNodesStartWithTheBodyThatCarriesThem) {
    const Bar b;
    // t_end: one period of the bar's axial mode, 4 L / sqrt(E / rho) = 27 ms
    const double v0 = 1.0, w = 10, h = 1e-5, t_end = 0.03;
    auto spun = [&](const std::string& motion, bool settle) {
        std::string text = bar_deck(b, v0, h, t_end);
        const std::string rest = "INITIAL_MOTION=\"REST\"";
        text.replace(text.find(rest), rest.size(), "INITIAL_MOTION=\"" + motion + "\"");
        const std::size_t at = text.find("V3=\"");
        const std::size_t end = text.find('"', at + 4);
        text.insert(end + 1, " V6=\"" + std::to_string(w) + "\"");
        if (settle)
            text.insert(text.find("  </SYSTEM.MODEL>"), "    <INITIAL.FE_MODEL FE_MODEL=\"Bar\" SETTLE_TIME=\"1e-3\"/>\n");
        return text;
    };
    for (const bool settle : {false, true}) {
        SCOPED_TRACE(settle ? "after a pre-stressed start" : "no pre-stressed start");
        TempDeck d(spun("BODY", settle), settle ? "settled.xml" : "plain.xml");
        HybridRun r(d.path);
        if (settle) {
            ASSERT_GT(occ::solver::settle(r.model, r.mb, r.fe, r.c), 0);
        }
        ASSERT_GT(r.mb.body_omega[0].norm(), 0.9 * w);
        double worst = 0;
        int free_nodes = 0;
        for (std::size_t n = 0; n < r.model.fe.node_ids.size(); ++n) {
            if (r.fe.prescribed[n]) continue;
            ++free_nodes;
            const Vec3 x(r.fe.x[3 * n], r.fe.x[3 * n + 1], r.fe.x[3 * n + 2]);
            const Vec3 rigid = r.mb.body_vel[0] + r.mb.body_omega[0].cross(x - r.mb.body_pos[0]);
            worst = std::max(worst, (Vec3(r.fe.v[3 * n], r.fe.v[3 * n + 1], r.fe.v[3 * n + 2]) - rigid).norm());
        }
        EXPECT_GT(free_nodes, 0);
        EXPECT_LT(worst, 1e-12 * v0);
    }
    // The strain energy the run stores, BODY against REST.
    auto strain_energy = [&](const std::string& motion) {
        TempDeck d(spun(motion, false), motion + ".xml");
        HybridRun r(d.path);
        double most = 0;
        for (int i = 0; i < static_cast<int>(std::lround(t_end / h)); ++i) {
            r.step();
            most = std::max(most, fe::energies(r.model.fe, r.fe).internal);
        }
        return most;
    };
    const double A = b.ly * b.lz, L = b.lx;
    const double centripetal = A * b.density * b.density * std::pow(w, 4) * std::pow(L, 5) / (15 * b.E);
    const double kinetic = 0.5 * bar_mass(b) * ((1 + 0.09) * v0 * v0 + w * w * L * L / 3);
    const double carried = strain_energy("BODY"), struck = strain_energy("REST");
    occ_test::record(occ_test::current_test(), "bar strain energy started with its body / the centripetal bound 5 U",
                     carried / (5 * centripetal), 1, "ratio");
    EXPECT_LT(carried, 5 * centripetal);
    EXPECT_GT(struck, 0.05 * kinetic);   // the contrast: started at rest, the support strikes it
    EXPECT_GT(struck, 10 * carried);
}

// The same deck through occusim's run loop: energy balance (kinetic + internal + hourglass
// - external work) stays within 1 % of the initial kinetic energy, and /kinematics holds
// the node coordinates with the mesh.
TEST(FeCoupling, RunWritesMeshNodesAndBalancedEnergy) {
    const Bar b;
    TempDeck d(bar_deck(b, 1.0, 2e-5, 0.01));
    const Model m = compile_file(d.path);
    const std::string out = (fs::path(d.dir) / "run.h5").string();
    {
        occ::output::RunInfo info;
        info.deck = d.path;
        occ::output::RunWriter w(out, info);
        const RunResult res = simulate(m, w, RunOptions{});
        ASSERT_TRUE(res.completed) << res.message;
    }
    occ::output::RunFile f(out);
    EXPECT_EQ(f.run().status, "completed");
    const auto kin = f.energy("kinetic"), bal = f.energy("balance_error");
    ASSERT_FALSE(kin.empty());
    double worst = 0;
    for (double e : bal) worst = std::max(worst, std::abs(e));
    const double rel = worst / kin.front();
    occ_test::record(occ_test::current_test(), "energy balance defect", rel, 0.01, "of the initial kinetic energy");
    EXPECT_LT(rel, 0.01);
    EXPECT_EQ(f.n_nodes(), static_cast<std::size_t>(m.fe.node_count()));
    const auto shape = f.shape("/kinematics/node_coordinates");
    ASSERT_EQ(shape.size(), 3u);
    EXPECT_EQ(shape[1], static_cast<std::size_t>(m.fe.node_count()));
    EXPECT_EQ(shape[0], f.kinematics_time().size());
    ASSERT_EQ(f.mesh_blocks().size(), 1u);
    EXPECT_EQ(f.mesh_blocks()[0].type, "hex8");
    EXPECT_EQ(f.mesh_blocks()[0].n_elements, static_cast<std::size_t>(b.nx * b.ny * b.nz));
}

// OUTPUT_FE in a deck with two FE models: PART_LIST="ALL" (the default) resolves to every PART
// of the deck and means the named FE model's own parts; ELEMENT_STRESS="ON" writes those parts'
// rows of /fe/<NAME>/hex8 (row for row /mesh/hex8) at every kinematics frame, and the other
// model's rows stay NaN.
TEST(FeCoupling, OutputFeAllIsTheFeModelsPartsAndWritesTheirStress) {
    Bar b;
    b.nx = 2;
    std::string text = bar_deck(b, 1.0, 2e-5, 0.002);
    std::string second = text.substr(text.find("    <FE_MODEL"), text.find("    </FE_MODEL>") - text.find("    <FE_MODEL"));
    second.replace(second.find("NAME=\"Bar\""), 10, "NAME=\"Bar2\"");
    second.replace(second.find("ID=\"1\" NAME=\"Bar2\""), 6, "ID=\"2\"");
    text.insert(text.find("  </SYSTEM.MODEL>"), second + "    </FE_MODEL>\n");
    text.insert(text.find("</MADYMO>"), "  <OUTPUT_FE NAME=\"Bar_stress\" FE_MODEL=\"/Sys/Bar\" ELEMENT_STRESS=\"ON\"/>\n");
    TempDeck d(text);
    const Model m = compile_file(d.path);
    ASSERT_EQ(m.fe.models.size(), 2u);
    ASSERT_EQ(m.fe_outputs.size(), 1u);
    ASSERT_EQ(m.fe_outputs[0].parts.size(), 1u);
    EXPECT_EQ(m.fe.parts[static_cast<std::size_t>(m.fe_outputs[0].parts[0])].fe_model, 0);
    EXPECT_EQ(m.fe_outputs[0].stress_blocks, std::vector<int>{0});
    EXPECT_NE(model_summary(m).find("element stress of 2 elements"), std::string::npos) << model_summary(m);
    const std::string out = (fs::path(d.dir) / "run.h5").string();
    {
        occ::output::RunWriter w(out, occ::output::RunInfo{d.path, "0"});
        const RunResult res = simulate(m, w, RunOptions{});
        ASSERT_TRUE(res.completed) << res.message;
    }
    occ::output::RunFile f(out);
    const std::size_t frames = f.kinematics_time().size();
    ASSERT_GT(frames, 1u);
    EXPECT_EQ(f.shape("/fe/Bar_stress/hex8/stress"), (std::vector<std::size_t>{frames, 4, 6}));
    const auto vm = f.read_doubles("/fe/Bar_stress/hex8/von_mises");
    ASSERT_EQ(vm.size(), frames * 4);
    EXPECT_GT(vm[4 * (frames - 1)], 0.0);             // the moving bar is stressed
    EXPECT_TRUE(std::isnan(vm[4 * (frames - 1) + 2]));   // FE model Bar2 is not listed
    EXPECT_FALSE(f.exists("/fe/Bar_stress/hex8/plastic_strain"));
}

// Selective mass scaling (MIN_STEP): dt ~ sqrt(density), so an element at half the minimum
// needs four times its mass; the scaled model's stable step is MIN_STEP / REDUCTION_FACTOR
// (exact for a uniform mesh, where every element is scaled alike), and the added mass is
// reported per part.
TEST(FeCoupling, MassScalingReachesTheMinimumStep) {
    const Bar b;
    TempDeck plain(bar_deck(b, 0, 1e-5, 1e-3));
    const Model m0 = compile_file(plain.path);
    const double dt0 = fe::initial_stable_step(m0.fe, m0.functions);
    const double rf = 0.9, min_step = 2 * rf * dt0;
    std::ostringstream ctl;
    ctl.precision(17);
    ctl << "      <CONTROL_FE_TIME_STEP REDUCTION_FACTOR=\"" << rf << "\" MIN_STEP=\"" << min_step << "\"/>\n";
    TempDeck scaled(bar_deck(b, 0, 1e-5, 1e-3, "", ctl.str()));
    const Model m = compile_file(scaled.path);
    double added = 0, total = 0;
    for (double a : m.fe.added_mass) added += a;
    for (double x : m.fe.mass) total += x;
    EXPECT_NEAR(added, 3 * bar_mass(b), 1e-9 * bar_mass(b));
    EXPECT_NEAR(total, 4 * bar_mass(b), 1e-9 * bar_mass(b));
    const double dt = fe::initial_stable_step(m.fe, m.functions);
    const double err = std::abs(rf * dt - min_step) / min_step;
    occ_test::record(occ_test::current_test(), "scaled step error", err, 1e-12, "relative");
    EXPECT_LT(err, 1e-12);
    const std::string summary = model_summary(m);
    EXPECT_NE(summary.find("mass scaling (MIN_STEP): Bar_prt +2.25 kg (300 % of its mass)"), std::string::npos) << summary;
}

// Threads take whole element batches and the assembly sums in a fixed order: 1 and 2
// threads give bit-identical states (design.md "Deterministic"). The bar is long enough
// for several batches.
TEST(FeCoupling, OneAndTwoThreadsAreBitIdentical) {
    Bar b;
    b.nx = 40;
    b.ny = 3;
    b.nz = 3;   // 360 elements: 6 batches
    TempDeck d(bar_deck(b, 2.0, 2e-5, 0.004));
    HybridRun one(d.path, 1), two(d.path, 2);
    for (int i = 0; i < 100; ++i) {
        one.step();
        two.step();
    }
    ASSERT_EQ(one.fe.x.size(), two.fe.x.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.fe.x.size(); ++i) differ += one.fe.x[i] != two.fe.x[i] || one.fe.v[i] != two.fe.v[i];
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(one.mb.q, two.mb.q);
    EXPECT_GT(std::abs(one.fe.v[3 * (one.model.fe.node_count() - 1)]), 0.0);   // the far end moved
}

// Subcycling (thesis B.2): the bar driven by its body, once with the multibody step equal to
// the FE step (one cycle per step) and once with a ten times longer multibody step (ten FE
// cycles per step). What changes is the multibody side: the body then integrates the bar's
// reaction (which oscillates at the bar's first mode, omega = pi c / 2L) with a ten times
// longer first-order step, and takes it once per step. The bar has nx elements along its
// length, so the first mode's period is 4 nx FE steps and omega h = 2 pi 10 / (4 nx): 0.16
// with nx = 100. The change is of order omega h times the bar-to-body mass ratio (0.05 / 2)
// times the dynamic amplification near resonance. Measured 5.4 % at omega h = 0.59 (nx = 24);
// even scaled only linearly that is 1.4 % at 0.16 (the extrapolated reactions make it scale
// closer to (omega h)^2): the far-end displacement must agree within 2 % of its peak.
TEST(FeCoupling, SubcyclingChangesTheResultLittle) {
    Bar b;
    b.nx = 100;
    b.ly = b.lz = 0.0125;
    b.E = 2e8;   // c ~ 520 m/s: first axial mode ~430 Hz, FE step ~5e-6 s
    TempDeck probe(bar_deck(b, 1.0, 1e-5, 1e-3));
    const Model m0 = compile_file(probe.path);
    const double dt_fe = 0.9 * fe::initial_stable_step(m0.fe, m0.functions);
    const double h1 = dt_fe * 0.999, h10 = 10 * h1;
    const int coarse_steps = 40;
    const double t_end = coarse_steps * h10;
    // The far end's displacement relative to the body, at the coarse steps' times.
    auto far_end = [&](double h, int& cycles) {
        TempDeck d(bar_deck(b, 1.0, h, t_end), "deck_" + std::to_string(std::lround(h * 1e9)) + ".xml");
        HybridRun r(d.path);
        cycles = r.c.cycles;
        std::vector<double> out;
        const int n = r.model.fe.node_count() - 1;   // node (nx, ny, nz): the far end
        const double x0 = r.model.fe.x0[3 * n];
        const int every = static_cast<int>(std::lround(h10 / h));
        for (int i = 1; i <= coarse_steps * every; ++i) {
            r.step();
            if (i % every == 0) out.push_back(r.fe.x[3 * n] - x0 - r.mb.body_pos[0].x());
        }
        return out;
    };
    int c1 = 0, c10 = 0;
    const auto a = far_end(h1, c1);
    const auto s = far_end(h10, c10);
    EXPECT_EQ(c1, 1);
    EXPECT_EQ(c10, 10);
    ASSERT_EQ(a.size(), s.size());
    double peak = 0, diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        peak = std::max(peak, std::abs(a[i]));
        diff = std::max(diff, std::abs(a[i] - s[i]));
    }
    ASSERT_GT(peak, 1e-6);
    occ_test::record(occ_test::current_test(), "far-end displacement difference", diff / peak, 0.02, "of its peak");
    EXPECT_LT(diff / peak, 0.02);
}

// An element that inverts stops the run: the message names the element id, its part, the
// deck line of its table row and the time; the file is closed with status=failed.
TEST(FeCoupling, InvertedElementFailsTheRunNamingIt) {
    Bar b;
    b.E = 1e4;   // a slow wave (3 m/s): the supported face crushes the first element
    TempDeck d(bar_deck(b, 200.0, 2e-5, 0.01));
    const Model m = compile_file(d.path);
    const std::string out = (fs::path(d.dir) / "run.h5").string();
    RunResult res;
    {
        occ::output::RunInfo info;
        info.deck = d.path;
        occ::output::RunWriter w(out, info);
        res = simulate(m, w, RunOptions{});
    }
    EXPECT_FALSE(res.completed);
    EXPECT_NE(res.message.find("element 1 of PART \"/Sys/Bar/Bar_prt\""), std::string::npos) << res.message;
    EXPECT_NE(res.message.find("deck.xml:"), std::string::npos) << res.message;
    EXPECT_NE(res.message.find("inverted"), std::string::npos) << res.message;
    EXPECT_EQ(res.message.rfind("t = ", 0), 0u) << res.message;
    occ::output::RunFile f(out);
    EXPECT_EQ(f.run().status, "failed");
    EXPECT_EQ(f.run().message, res.message);
}

namespace {

// A bar hanging along -z from a body fixed in space (JOINT.BRAC), its top face supported,
// under gravity; nu = 0, so the static elongation is the 1-D one.
std::string hanging_deck(double settle_time, double t_end) {
    const int nz = 10;
    const double L = 0.5, a = 0.05;
    const fe::BoxMesh mesh = fe::box_mesh(1, 1, nz, {a, a, L}, {-a / 2, -a / 2, -L});
    std::ostringstream o;
    o.precision(17);
    o << "<MADYMO RELEASE=\"R2021\">\n"
      << "  <CONTROL_ANALYSIS.TIME TIME_END=\"" << t_end << "\" TIME_STEP=\"1e-4\"/>\n"
      << "  <CONTROL_OUTPUT TIME_STEP=\"1e-3\"/>\n"
      << "  <FUNCTION.XY NAME=\"G\"><TABLE TYPE=\"XY_PAIR\"><![CDATA[\n | XI YI |\n 0 -9.81\n 1 -9.81\n ]]></TABLE></FUNCTION.XY>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n"
      << "    <BODY.RIGID ID=\"1\" NAME=\"Ceiling\" MASS=\"1\" INERTIA=\"0.1 0.1 0.1 0 0 0\"/>\n"
      << "    <JOINT.BRAC ID=\"1\" NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Ceiling\"/></JOINT.BRAC>\n"
      << "    <FE_MODEL ID=\"1\" NAME=\"Bar\">\n";
    o << occ_test::box_tables(mesh);
    std::string top;
    for (int j = 0; j <= 1; ++j)
        for (int i = 0; i <= 1; ++i) top += (top.empty() ? "" : " ") + std::to_string(mesh.node(i, j, nz) + 1);
    o << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Rubber\" DENSITY=\"1000\" E=\"1e6\" NU=\"0\"/>\n"
      << "      <PROPERTY.SOLID8 ID=\"1\" NAME=\"Solid\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Bar_prt\" MATERIAL=\"Rubber\" PROPERTY=\"Solid\"/>\n"
      << "      <SUPPORT NAME=\"Top\" BODY=\"Ceiling\" NODE_LIST=\"" << top << "\"/>\n"
      << "    </FE_MODEL>\n";
    if (settle_time > 0) o << "    <INITIAL.FE_MODEL FE_MODEL=\"Bar\" SETTLE_TIME=\"" << settle_time << "\"/>\n";
    o << "  </SYSTEM.MODEL>\n  <LOAD.SYSTEM_ACC NAME=\"Gravity\" AZ_FUNC=\"G\" SYSTEM_LIST=\"Sys\"/>\n</MADYMO>\n";
    return o.str();
}

}  // namespace

// Pre-stressed start (thesis 7.4 names its absence as a flaw): the hanging bar settles before
// TIME_START to its static elongation rho g L^2 / (2 E) = 1.226 mm (nodal values of linear
// elements are exact for this 1-D problem with lumped loads; the strain is 0.25 %, so the
// large-deformation kinematics change it by ~0.1 %; the settling's residual motion decays by
// e^-10: tolerance 1 %), starts at rest, and then stays there: its tip moves less than 2 % of
// the elongation over the run, where a bar released unsettled swings between 0 and twice it.
TEST(FeCoupling, PreStressedStartBeginsInStaticEquilibrium) {
    const double rho = 1000, g = 9.81, L = 0.5, E = 1e6, delta = rho * g * L * L / (2 * E);
    auto tip_history = [&](double settle) {
        TempDeck d(hanging_deck(settle, 0.3), settle > 0 ? "settled.xml" : "released.xml");
        HybridRun r(d.path);
        settle > 0 ? (void)occ::solver::settle(r.model, r.mb, r.fe, r.c) : (void)0;
        const int tip = 0;   // node (0, 0, 0): the bottom corner (box_mesh numbering)
        std::vector<double> u{r.fe.x[3 * tip + 2] - r.model.fe.x0[3 * tip + 2]};
        double vmax = 0;
        for (double v : r.fe.v) vmax = std::max(vmax, std::abs(v));
        EXPECT_EQ(vmax, 0.0);   // starts at rest
        for (int i = 0; i < 3000; ++i) {
            r.step();
            u.push_back(r.fe.x[3 * tip + 2] - r.model.fe.x0[3 * tip + 2]);
        }
        return u;
    };
    const auto settled = tip_history(1.0);
    const double err = std::abs(-settled.front() - delta) / delta;
    occ_test::record(occ_test::current_test(), "settled elongation error", err, 0.01, "relative");
    EXPECT_LT(err, 0.01) << settled.front();
    double drift = 0;
    for (double u : settled) drift = std::max(drift, std::abs(u - settled.front()));
    occ_test::record(occ_test::current_test(), "tip motion after the start", drift / delta, 0.02, "of the elongation");
    EXPECT_LT(drift / delta, 0.02);
    const auto released = tip_history(0);
    double lowest = 0;
    for (double u : released) lowest = std::min(lowest, u);
    EXPECT_GT(-lowest, 1.5 * delta);   // without settling it overshoots (dynamic factor ~2)
}

// Per-model FE steps (thesis B.2: FE models not in contact subcycle independently). Two
// bars on two free bodies of two systems, one 100 times stiffer (10 times the wave speed):
// each FE model runs its own cycles, the soft one ten times fewer, and the soft bar's
// motion is the same, bit for bit, as in a deck without the stiff one: nothing of one FE
// model's step leaks into the other's. (With one FE step for all models the soft bar ran at
// the stiff bar's step and its result differed.)
TEST(FeCoupling, EachFeModelRunsItsOwnStep) {
    Bar soft, stiff;
    soft.nx = stiff.nx = 60;   // 5 mm elements: the soft bar needs a few cycles too
    stiff.E = 100 * soft.E;
    const double h = 2e-4, t_end = 0.02;   // omega h = 0.18 for the stiff bar on its 2 kg body
    const std::string a = bar_deck(soft, 1.0, h, t_end), b = bar_deck(stiff, -0.5, h, t_end);
    // deck b's system, renamed, after deck a's
    const std::size_t sys_a = b.find("  <SYSTEM.MODEL"), sys_end = b.find("</MADYMO>");
    std::string second = b.substr(sys_a, sys_end - sys_a);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"ID=\"1\" NAME=\"Sys\"", "ID=\"2\" NAME=\"Sys2\""},
                                   {"NAME=\"Base\"", "NAME=\"Base2\""}, {"BODY=\"Base\"", "BODY=\"Base2\""},
                                   {"NAME=\"Base_jnt\"", "NAME=\"Base2_jnt\""}, {"JOINT=\"Base_jnt\"", "JOINT=\"Base2_jnt\""},
                                   {"NAME=\"Bar\"", "NAME=\"Bar2\""}})
        for (std::size_t at = second.find(from); at != std::string::npos; at = second.find(from, at + to.size()))
            second.replace(at, from.size(), to);
    std::string both = a;
    both.insert(both.find("</MADYMO>"), second);
    TempDeck alone(a, "alone.xml"), pair(both, "pair.xml");
    HybridRun r1(alone.path), r2(pair.path);
    ASSERT_EQ(r2.model.fe.models.size(), 2u);
    const int soft_cycles = r2.c.model_cycles[0], stiff_cycles = r2.c.model_cycles[1];
    EXPECT_EQ(soft_cycles, r1.c.model_cycles[0]);
    // the stable steps' ratio is 1/10: k = ceil(h / dt) gives k_stiff >= 10 h / dt_soft > 10 (k_soft - 1)
    EXPECT_GT(soft_cycles, 1);
    EXPECT_GT(stiff_cycles, 10 * (soft_cycles - 1));
    const int n_soft = r1.model.fe.node_count();
    double worst = 0, peak = 0;
    for (int s = 0; s < static_cast<int>(std::lround(t_end / h)); ++s) {
        r1.step();
        r2.step();
        for (int i = 0; i < 3 * n_soft; ++i) {
            worst = std::max(worst, std::abs(r1.fe.x[static_cast<std::size_t>(i)] - r2.fe.x[static_cast<std::size_t>(i)]));
            peak = std::max(peak, std::abs(r1.fe.x[static_cast<std::size_t>(i)] - r1.model.fe.x0[static_cast<std::size_t>(i)]));
        }
    }
    ASSERT_GT(peak, 1e-3);   // it moved
    occ_test::record(occ_test::current_test(), "soft bar alone vs beside a stiff one (max node difference)", worst, 0.0,
                     "m");
    EXPECT_EQ(worst, 0.0);
}
