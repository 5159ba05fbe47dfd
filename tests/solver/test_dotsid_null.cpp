// The NULL geometry of the hybrid DoTSID's rigid parts (decks/dotsid/dotsid_null_geometry.xml,
// docs/dotsid.md section 9.7): closed, outward, massless quadrilateral surfaces, each supported
// wholly on the body it belongs to, setting no time step, and moving rigidly with that body.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_quality.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"
#include "support/verification.hpp"
#include "test_deck_util.hpp"

namespace fs = std::filesystem;
using namespace occ;
using occ::solver::Vec3;

namespace {

const std::string kSource = OCC_SOURCE_DIR;
const std::string kLgi = kSource + "/decks/lgi/lgi_50_00_00.xml";

// Each NULL FE model and the body it belongs to (what the deck must support it on: written
// here, not read from the model, so that a part supported on the wrong body fails).
const std::vector<std::pair<std::string, std::string>> kNull = {
    {"HeadNull_fem", "Head_bod"},           {"NeckNull_fem", "Neck_bod"},
    {"LumbarLowNull_fem", "Lumbar_low_bod"}, {"LumbarUpNull_fem", "Lumbar_up_bod"},
    {"SpineBoxNull_fem", "Thorax_bod"},     {"FemurNull_L_fem", "Femur_L_bod"},
    {"FemurNull_R_fem", "Femur_R_bod"},     {"KneeNull_L_fem", "PostKnee_L_bod"},
    {"KneeNull_R_fem", "PostKnee_R_bod"},   {"LowerLegNull_L_fem", "Tibia_L_bod"},
    {"LowerLegNull_R_fem", "Tibia_R_bod"},  {"FootNull_L_fem", "Foot_L_bod"},
    {"FootNull_R_fem", "Foot_R_bod"},       {"DamperNull_fem", "Damper_bod"},
    {"DamperRodNull_fem", "DamperRod_bod"},
};

// Each NULL model's extent in its body's frame (x, y, z min and max, m; docs/dotsid.md 9.7): where
// the mesh sits on its body (a part placed with another body's frame would be elsewhere).
const std::map<std::string, std::array<double, 6>> kExtent = {
    {"HeadNull_fem", {-0.088, 0.112, -0.0775, 0.0775, -0.085, 0.155}},
    {"NeckNull_fem", {-0.040, 0.040, -0.040, 0.040, 0.0, 0.1212}},
    {"LumbarLowNull_fem", {-0.0392, 0.0368, -0.038, 0.038, 0.0, 0.0643}},
    {"LumbarUpNull_fem", {-0.0368, 0.0392, -0.038, 0.038, 0.0, 0.0643}},
    {"SpineBoxNull_fem", {-0.075, 0.015, -0.040, 0.040, 0.0, 0.3105}},
    {"FemurNull_L_fem", {-0.020, 0.367, -0.020, 0.020, -0.020, 0.020}},
    {"FemurNull_R_fem", {-0.020, 0.367, -0.020, 0.020, -0.020, 0.020}},
    {"KneeNull_L_fem", {-0.010, 0.110, -0.050, 0.050, -0.050, 0.060}},
    {"KneeNull_R_fem", {-0.010, 0.110, -0.050, 0.050, -0.050, 0.060}},
    {"LowerLegNull_L_fem", {-0.040, 0.060, -0.045, 0.045, -0.400, 0.0}},
    {"LowerLegNull_R_fem", {-0.040, 0.060, -0.045, 0.045, -0.400, 0.0}},
    {"FootNull_L_fem", {-0.060, 0.200, -0.050, 0.050, -0.080, 0.0}},
    {"FootNull_R_fem", {-0.060, 0.200, -0.050, 0.050, -0.080, 0.0}},
    {"DamperNull_fem", {-0.020, 0.020, 0.0, 0.070, -0.020, 0.020}},
    {"DamperRodNull_fem", {-0.008, 0.008, -0.070, 0.0, -0.008, 0.008}},
};

solver::Model compile_text(const std::string& text, const std::string& name) {
    parser::Deck deck = parser::read_deck_text(text, name);
    parser::DeckIndex ix(deck);
    return solver::compile(ix);
}

using occ::solver::testing::slurp;

int model_index(const solver::Model& m, const std::string& name) {
    for (std::size_t i = 0; i < m.fe.models.size(); ++i)
        if (m.fe.models[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no FE model " << name;
    return -1;
}

int body_index(const solver::Model& m, const std::string& name) {
    for (std::size_t i = 0; i < m.bodies.size(); ++i)
        if (m.bodies[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no body " << name;
    return -1;
}

// The quadrilaterals (node indices) of FE model `fem`'s blocks, and whether every block is a
// NULL-material MEM4 part.
std::vector<std::array<int, 4>> quads_of(const solver::Model& m, int fem, bool& all_null_mem4) {
    std::vector<std::array<int, 4>> q;
    all_null_mem4 = true;
    for (const auto& b : m.fe.blocks) {
        const auto& part = m.fe.parts[static_cast<std::size_t>(b.part)];
        if (b.count == 0 || m.fe.node_model[static_cast<std::size_t>(b.nodes[0])] != fem) continue;
        if (b.formulation != solver::fe::Formulation::Membrane4 ||
            m.fe.materials[static_cast<std::size_t>(part.material)].kind != solver::fe::MaterialKind::Null)
            all_null_mem4 = false;
        if (b.formulation != solver::fe::Formulation::Membrane4) continue;
        for (int e = 0; e < b.count; ++e)
            q.push_back({b.nodes[4 * e], b.nodes[4 * e + 1], b.nodes[4 * e + 2], b.nodes[4 * e + 3]});
    }
    return q;
}

Vec3 x0(const solver::Model& m, int n) {
    const auto i = 3 * static_cast<std::size_t>(n);
    return {m.fe.x0[i], m.fe.x0[i + 1], m.fe.x0[i + 2]};
}

}  // namespace

// Every rigid part of section 9.7 is there, a closed surface of NULL membranes facing outward
// (each edge shared by exactly two of its quadrilaterals, run through in opposite senses; the
// volume it encloses by the divergence theorem positive), every node supported on its own body,
// of zero mass; the bodies carrying only NULL geometry keep their table values (no compensation
// takes anything off them), and no NULL model has a stable step (nothing deformable: it cycles
// once per multibody step and sets no other model's step).
TEST(DotsidNull, RigidPartsAreClosedMasslessSurfacesOnTheirBodies) {
    const solver::Model m = compile_text(slurp(kLgi), kLgi);
    solver::fe::FeState fe;
    solver::fe::init(m.fe, m.functions, fe);
    const std::string t = occ_test::current_test();
    for (const auto& [fem_name, body_name] : kNull) {
        const int fem = model_index(m, "/DoTSID/" + fem_name);
        const int body = body_index(m, "/DoTSID/" + body_name);
        ASSERT_GE(fem, 0);
        ASSERT_GE(body, 0);
        bool null_mem4 = false;
        const std::vector<std::array<int, 4>> quads = quads_of(m, fem, null_mem4);
        EXPECT_TRUE(null_mem4) << fem_name << ": not only MATERIAL.NULL MEM4";
        ASSERT_GE(quads.size(), 100u) << fem_name;
        // closed and consistently oriented
        std::map<std::pair<int, int>, int> edges;
        for (const auto& q : quads)
            for (int i = 0; i < 4; ++i) ++edges[{q[i], q[(i + 1) % 4]}];
        int open = 0;
        for (const auto& [e, count] : edges)
            if (count != 1 || edges.count({e.second, e.first}) == 0 || edges.at({e.second, e.first}) != 1) ++open;
        EXPECT_EQ(open, 0) << fem_name << ": edges not shared by exactly two quadrilaterals in opposite senses";
        double volume = 0;
        for (const auto& q : quads)
            for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}})
                volume += x0(m, tri[0]).dot(x0(m, tri[1]).cross(x0(m, tri[2]))) / 6;
        EXPECT_GT(volume, 1e-5) << fem_name << ": faces inward (or no volume)";
        // every node of the model supported on its body, massless
        const auto& r = fe.ranges[static_cast<std::size_t>(fem)];
        std::vector<int> on(m.fe.node_ids.size(), -2);
        for (const auto& s : m.fe.supports)
            for (int n : s.nodes) on[static_cast<std::size_t>(n)] = s.body;
        int wrong = 0;
        double mass = 0;
        for (int n = r.node_begin; n < r.node_end; ++n) {
            if (on[static_cast<std::size_t>(n)] != body) ++wrong;
            mass += m.fe.mass[static_cast<std::size_t>(n)];
        }
        EXPECT_GT(r.node_end - r.node_begin, 100) << fem_name;
        EXPECT_EQ(wrong, 0) << fem_name << ": nodes not supported on " << body_name;
        // where it sits in its body's frame (the supports' local positions)
        std::array<double, 6> box{1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
        for (const auto& s : m.fe.supports)
            for (std::size_t i = 0; i < s.nodes.size(); ++i)
                if (m.fe.node_model[static_cast<std::size_t>(s.nodes[i])] == fem)
                    for (int k = 0; k < 3; ++k)
                        box[2 * k] = std::min(box[2 * k], s.local[i][k]), box[2 * k + 1] = std::max(box[2 * k + 1], s.local[i][k]);
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(box[k], kExtent.at(fem_name)[k], 1e-6) << fem_name << " extent " << k;
        EXPECT_EQ(mass, 0.0) << fem_name;
        // it sets no step: nothing deformable in it
        EXPECT_FALSE(std::isfinite(r.dt_stable)) << fem_name << " has a stable step " << r.dt_stable;
        occ_test::record(t, fem_name + ": nodes' mass, kg", mass, 0, "kg");
    }
    // Each is among the parts DotsidHybrid.NoElementStartsBadlyShaped judges, and passes it
    // (scaled Jacobian above 0.5, aspect ratio below 4).
    const std::vector<solver::fe::PartQuality> quality = solver::fe::part_quality(m.fe);
    for (const auto& [fem_name, body_name] : kNull) {
        int judged = 0;
        for (const auto& q : quality) {
            const solver::fe::Part& part = m.fe.parts[static_cast<std::size_t>(q.part)];
            if (part.name.rfind("/DoTSID/" + fem_name + "/", 0) != 0) continue;
            ++judged;
            EXPECT_GT(q.worst_jacobian, 0.5) << part.name;
            EXPECT_LT(q.worst_aspect, 4) << part.name;
        }
        EXPECT_EQ(judged, 1) << fem_name << " is not judged";
    }
    // The bodies with nothing but NULL geometry move exactly what they would move with no FE on
    // them: the multibody dummy's (the deck's) values combined with an empty set of nodes, as the
    // compiler combines every body with its supported nodes (solver::combine: the deck's centre
    // of gravity and inertia come back to round-off, 1e-17, with or without the NULL nodes).
    const solver::Model mb = compile_text(slurp(kSource + "/decks/dotsid/dotsid_mb.xml"), kSource + "/decks/dotsid/dotsid_mb.xml");
    for (const char* name : {"Head_bod", "Neck_bod", "Lumbar_low_bod", "Lumbar_up_bod", "Femur_L_bod", "Femur_R_bod",
                             "PostKnee_L_bod", "PostKnee_R_bod", "Tibia_L_bod", "Tibia_R_bod", "Foot_L_bod", "Foot_R_bod",
                             "Damper_bod", "DamperRod_bod"}) {
        const solver::Body& b = m.bodies[static_cast<std::size_t>(body_index(m, std::string("/DoTSID/") + name))];
        EXPECT_EQ(b.fe.mass, 0.0) << name;
        EXPECT_EQ(b.fe_attached.mass, 0.0) << name;
        const solver::Body& r = mb.bodies[static_cast<std::size_t>(body_index(mb, std::string("/DoTSID/") + name))];
        const solver::MassProperties bare = solver::combine({r.mass, r.com, r.inertia}, solver::MassProperties{}, +1);
        EXPECT_EQ(b.mass, r.mass) << name;
        EXPECT_EQ((b.com - bare.com).norm(), 0.0) << name;
        EXPECT_EQ((b.inertia - bare.inertia).norm(), 0.0) << name;
        EXPECT_LT((b.inertia - r.inertia).norm(), 1e-15 * r.inertia.norm()) << name;
    }
}

// A short run of the LGI 50/00/00 deck with the whole dummy spun and thrown (an initial angular
// velocity of 10 rad/s about each axis and 1 m/s up at the H-point, so that every body turns by
// several degrees, and the impactor strikes as usual), the pre-stressed start left out (it holds
// the bodies: nothing to see in it): at every kinematics frame each NULL part's nodes sit where
// their body's pose puts their initial position in its frame, to round-off (1e-12 m: coordinates
// under 1 m, a double's 2e-16 of them over 600 steps of x += v h; measured 2e-16), so the
// distances between its nodes are those it started with.
TEST(DotsidNull, MovesRigidlyWithItsBody) {
    std::string text = slurp(kLgi);
    const std::string root = "<MADYMO RELEASE=\"R2021\">";
    const auto at = text.find(root);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + root.size(),
                "\n  <DEFINE VAR_NAME=\"VEL_PELVIS_V3\" VALUE=\"1\"/>"
                "\n  <DEFINE VAR_NAME=\"VEL_PELVIS_V4\" VALUE=\"10\"/>"
                "\n  <DEFINE VAR_NAME=\"VEL_PELVIS_V5\" VALUE=\"10\"/>"
                "\n  <DEFINE VAR_NAME=\"VEL_PELVIS_V6\" VALUE=\"10\"/>\n");
    solver::Model m = compile_text(text, kLgi);
    for (auto& info : m.fe.models) info.settle_time = 0;
    m.control.output_step_ani = 5e-4;
    const fs::path out = fs::temp_directory_path() / ("occ_null_" + std::to_string(::getpid()) + ".h5");
    solver::RunResult result;
    {
        output::RunWriter w(out.string(), output::RunInfo{kLgi, "0"});
        solver::RunOptions o;
        o.end_time = 0.006;
        result = solver::simulate(m, w, o);
    }
    ASSERT_TRUE(result.completed) << result.message;
    const output::RunFile f(out.string());
    const std::vector<double> kt = f.kinematics_time();
    ASSERT_GE(kt.size(), 10u);
    const std::size_t frames = kt.size(), nn = f.n_nodes();
    ASSERT_EQ(nn, m.fe.node_ids.size());
    const std::vector<std::string> bodies = f.body_names();
    const std::vector<double> xyz = f.read_doubles("/kinematics/node_coordinates"), pos = f.read_doubles("/kinematics/body_position"),
                              rot = f.read_doubles("/kinematics/body_orientation");
    const std::size_t nb = bodies.size();
    auto node = [&](std::size_t k, std::size_t n) {
        const std::size_t i = 3 * (k * nn + n);
        return Vec3(xyz[i], xyz[i + 1], xyz[i + 2]);
    };
    solver::fe::FeState fe;
    solver::fe::init(m.fe, m.functions, fe);
    const std::string t = occ_test::current_test();
    for (const auto& [fem_name, body_name] : kNull) {
        const int fem = model_index(m, "/DoTSID/" + fem_name);
        std::size_t b = nb;
        for (std::size_t i = 0; i < nb; ++i)
            if (bodies[i] == "/DoTSID/" + body_name) b = i;
        ASSERT_LT(b, nb) << body_name;
        auto pose = [&](std::size_t k) {
            const double* q = &rot[4 * (k * nb + b)];
            const Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
            return std::make_pair(Vec3(pos[3 * (k * nb + b)], pos[3 * (k * nb + b) + 1], pos[3 * (k * nb + b) + 2]),
                                  r.normalized().toRotationMatrix());
        };
        const auto [p0, R0] = pose(0);
        const auto& r = fe.ranges[static_cast<std::size_t>(fem)];
        double off = 0, stretch = 0, travel = 0, turn = 0;
        for (std::size_t k = 1; k < frames; ++k) {
            const auto [p, R] = pose(k);
            turn = std::max(turn, Eigen::AngleAxisd(R * R0.transpose()).angle());
            for (int n = r.node_begin; n < r.node_end; ++n) {
                const Vec3 local = R0.transpose() * (node(0, static_cast<std::size_t>(n)) - p0);
                const Vec3 x = node(k, static_cast<std::size_t>(n));
                off = std::max(off, (x - (p + R * local)).norm());
                travel = std::max(travel, (x - node(0, static_cast<std::size_t>(n))).norm());
                // against the next node of the model: the distances between its nodes unchanged
                if (n + 1 < r.node_end)
                    stretch = std::max(stretch, std::abs((x - node(k, static_cast<std::size_t>(n) + 1)).norm() -
                                                         (node(0, static_cast<std::size_t>(n)) - node(0, static_cast<std::size_t>(n) + 1)).norm()));
            }
        }
        occ_test::record(t, fem_name + ": nodes off their body's pose, m", off, 1e-12, "m");
        occ_test::record(t, fem_name + ": change of distances between nodes, m", stretch, 1e-12, "m");
        EXPECT_LT(off, 1e-12) << fem_name << " on " << body_name;
        EXPECT_LT(stretch, 1e-12) << fem_name;
        // the motion is real: every body turned by more than 2 degrees and its nodes travelled
        EXPECT_GT(turn, 2 * M_PI / 180) << body_name;
        EXPECT_GT(travel, 0.005) << fem_name;
    }
    fs::remove(out);
}

namespace {

// One FE model: a 0.1 m ISOLIN cube (E 1 MPa, rho 1000: c = 32 m/s, a step of about 3 ms) and,
// when `with_null`, a 1 mm square of NULL membrane supported on the body beside it, with the
// source's leg contact stiffness (CONTACT_E 2.5e7, table F1) and a mass (DENSITY_NULL 100: a
// massless element has no step at all): were it an element with a step, its own (1 mm at
// c = 500 m/s: 2 us) would be the model's.
solver::Model cube_deck(bool with_null) {
    std::ostringstream o;
    o << "<MADYMO RELEASE=\"R2021\">\n"
      << "  <CONTROL_ANALYSIS.TIME TIME_END=\"0.001\" TIME_STEP=\"1e-5\"/>\n"
      << "  <SYSTEM.MODEL ID=\"1\" NAME=\"Sys\">\n"
      << "    <BODY.RIGID NAME=\"Base\" MASS=\"1\" INERTIA=\"1 1 1 0 0 0\"/>\n"
      << "    <JOINT.BRAC NAME=\"Fix\"><CRDSYS_OBJECT_2.MB BODY=\"Base\"/></JOINT.BRAC>\n"
      << "    <FE_MODEL ID=\"1\" NAME=\"Fem\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n"
      << "      1 0 0 0\n      2 0.1 0 0\n      3 0.1 0.1 0\n      4 0 0.1 0\n"
      << "      5 0 0 0.1\n      6 0.1 0 0.1\n      7 0.1 0.1 0.1\n      8 0 0.1 0.1\n";
    if (with_null) o << "      9 0 0 -0.01\n      10 0.001 0 -0.01\n      11 0.001 0.001 -0.01\n      12 0 0.001 -0.01\n";
    o << "      ]]></TABLE>\n"
      << "      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n      1 1 1 2 3 4 5 6 7 8\n      ]]></TABLE>\n";
    if (with_null) o << "      <TABLE TYPE=\"ELEMENT.QUAD4\"><![CDATA[\n      | ID PART N1 N2 N3 N4 |\n      2 2 9 10 11 12\n      ]]></TABLE>\n";
    o << "      <MATERIAL.ISOLIN ID=\"1\" NAME=\"Rubber_mat\" DENSITY=\"1000\" E=\"1e6\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 ID=\"1\" NAME=\"Solid_prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Cube_prt\" MATERIAL=\"Rubber_mat\" PROPERTY=\"Solid_prp\"/>\n";
    if (with_null)
        o << "      <MATERIAL.NULL ID=\"2\" NAME=\"Null_mat\" DENSITY_NULL=\"100\" CONTACT_E=\"2.5e7\" CONTACT_NU=\"0.3\"/>\n"
          << "      <PROPERTY.MEM4 ID=\"2\" NAME=\"Null_prp\" THICK=\"0.001\"/>\n"
          << "      <PART ID=\"2\" NAME=\"Null_prt\" MATERIAL=\"Null_mat\" PROPERTY=\"Null_prp\"/>\n"
          << "      <GROUP_FE NAME=\"Null_nod\" NODE_LIST=\"9:12\"/>\n"
          << "      <SUPPORT NAME=\"Null_sup\" BODY=\"Base\" GROUP_LIST=\"Null_nod\"/>\n";
    o << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n</MADYMO>\n";
    return compile_text(o.str(), "null_in_a_deformable_model.xml");
}

}  // namespace

// A NULL part inside a deformable FE model does not set its step: rigid and NULL parts have no
// element batches (solver/fe/fe.cpp), so the model's stable step is its deformable elements'
// alone, bit for bit the same with and without the NULL square.
TEST(DotsidNull, ANullPartInADeformableModelSetsNoStep) {
    const solver::Model with = cube_deck(true), without = cube_deck(false);
    solver::fe::FeState a, b;
    solver::fe::init(with.fe, with.functions, a);
    solver::fe::init(without.fe, without.functions, b);
    ASSERT_TRUE(std::isfinite(b.ranges[0].dt_stable) && b.ranges[0].dt_stable > 1e-4) << b.ranges[0].dt_stable;
    occ_test::record(occ_test::current_test(), "stable step with the NULL square / without", a.ranges[0].dt_stable / b.ranges[0].dt_stable,
                     1, "-");
    EXPECT_EQ(a.ranges[0].dt_stable, b.ranges[0].dt_stable);
}
