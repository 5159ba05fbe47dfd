// The cost of FE contact at one FE cycle against the cycle's element work (issue 5: contact at
// most 30 % of the step). Two SHELL4 sheets of n x n elements, 10 mm, 2 mm thick, 1 mm apart
// so that every node of the upper one presses into the lower one (the worst case: all slave
// nodes touching), in one FE model:
//   BM_FeCycle          one fe::step of the model (the elements' forces, the node update)
//   BM_FeFeContact      fe_contact_forces of a CONTACT.FE_FE upper -> lower (search update,
//                       node-segment projections, forces), then the work of its forces
//   BM_MbFeContact      the same with the lower sheet's nodes against a SURFACE.PLANE (MB_FE)
//   BM_FeFeSolids       CONTACT.FE_FE between two foam blocks of n x n x 1 hexahedra, the upper's
//                       bottom 0.1 mm into the lower's top (every slave node of that face
//                       touching), with EDGE_TO_EDGE OFF (second argument 0) and ON (1): what the
//                       edges cost where they find nothing (the faces' edges are flat, the rims
//                       meet none)
// The counter ns_per_node is per contact node; compare BM_*Contact with BM_FeCycle at one n.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/contact/contact_fe.hpp"
#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/compile.hpp"

namespace {

using namespace occ::solver;

// Both decks' start: the time, a linear contact stress of 1e9 Pa/m named "chr".
const char* kHead =
    "<MADYMO>\n  <CONTROL_ANALYSIS.TIME TIME_END=\"1e-3\" TIME_STEP=\"1e-5\"/>\n"
    "  <FUNCTION.XY NAME=\"stress\"><TABLE TYPE=\"XY_PAIR\">| XI YI |\n0 0\n1 1e9\n</TABLE></FUNCTION.XY>\n"
    "  <CHARACTERISTIC.CONTACT NAME=\"chr\" CONTACT_MODEL=\"STRESS\" LOAD_FUNC=\"stress\"/>\n";
constexpr double kElement = 0.01;   // element edge (m)

std::string sheets_deck(int n, bool fe_fe) {
    std::ostringstream o;
    o.precision(10);
    const double l = kElement;
    const int nn = (n + 1) * (n + 1);
    o << kHead << "  <SYSTEM.REF_SPACE NAME=\"Ground\">\n"
      << "    <SURFACE.PLANE NAME=\"Floor\" POINT_1=\"-1 -1 0.0005\" POINT_2=\"2 -1 0.0005\" POINT_3=\"-1 2 0.0005\"/>\n"
      << "  </SYSTEM.REF_SPACE>\n  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\">| ID X Y Z |\n";
    for (int s = 0; s < 2; ++s)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                o << s * nn + i + (n + 1) * j + 1 << " " << i * l << " " << j * l << " " << s * 0.001 << "\n";
    o << "      </TABLE>\n      <TABLE TYPE=\"ELEMENT.QUAD4\">| ID PART N1 N2 N3 N4 |\n";
    int e = 0;
    for (int s = 0; s < 2; ++s)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = s * nn + i + (n + 1) * j + 1;
                o << ++e << " " << s + 1 << " " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
            }
    o << "      </TABLE>\n"
      << "      <MATERIAL.ISOLIN NAME=\"Steel\" DENSITY=\"7800\" E=\"2.1e11\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SHELL4 NAME=\"Prp\" THICK=\"0.002\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Lower\" MATERIAL=\"Steel\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Upper\" MATERIAL=\"Steel\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Lower_grp\" PART_LIST=\"Lower\"/>\n      <GROUP_FE NAME=\"Upper_grp\" PART_LIST=\"Upper\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n";
    if (fe_fe)
        o << "  <CONTACT.FE_FE NAME=\"C\" MASTER_SURFACE=\"/S/F/Lower_grp\" SLAVE_SURFACE=\"/S/F/Upper_grp\">"
             "<CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n";
    else
        o << "  <CONTACT.MB_FE NAME=\"C\" MASTER_SURFACE=\"/Ground/Floor\" SLAVE_SURFACE=\"/S/F/Lower_grp\">"
             "<CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.MB_FE>\n";
    o << "</MADYMO>\n";
    return o.str();
}

std::string blocks_deck(int n, bool edges) {
    std::ostringstream o;
    o.precision(10);
    const double l = kElement;
    const int nn = (n + 1) * (n + 1);
    o << kHead << "  <SYSTEM.MODEL NAME=\"S\">\n    <FE_MODEL NAME=\"F\">\n"
      << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\">| ID X Y Z |\n";
    const double z[4] = {0, l, l - 1e-4, 2 * l - 1e-4};   // lower block's layers, then the upper's
    for (int s = 0; s < 4; ++s)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) o << s * nn + i + (n + 1) * j + 1 << " " << i * l << " " << j * l << " " << z[s] << "\n";
    o << "      </TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\">| ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
    int e = 0;
    for (int b = 0; b < 2; ++b)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = 2 * b * nn + i + (n + 1) * j + 1;
                o << ++e << " " << b + 1 << " " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << " " << a + nn << " "
                  << a + nn + 1 << " " << a + nn + n + 2 << " " << a + nn + n + 1 << "\n";
            }
    o << "      </TABLE>\n"
      << "      <MATERIAL.ISOLIN NAME=\"Foam\" DENSITY=\"100\" E=\"1e6\" NU=\"0.3\"/>\n"
      << "      <PROPERTY.SOLID8 NAME=\"Prp\"/>\n"
      << "      <PART ID=\"1\" NAME=\"Lower\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n"
      << "      <PART ID=\"2\" NAME=\"Upper\" MATERIAL=\"Foam\" PROPERTY=\"Prp\"/>\n"
      << "      <GROUP_FE NAME=\"Lower_grp\" PART_LIST=\"Lower\"/>\n      <GROUP_FE NAME=\"Upper_grp\" PART_LIST=\"Upper\"/>\n"
      << "    </FE_MODEL>\n  </SYSTEM.MODEL>\n"
      << "  <CONTACT.FE_FE NAME=\"C\" MASTER_SURFACE=\"/S/F/Lower_grp\" SLAVE_SURFACE=\"/S/F/Upper_grp\" EDGE_TO_EDGE=\""
      << (edges ? "ON" : "OFF") << "\"><CONTACT_FORCE.CHAR CHAR=\"chr\"/></CONTACT.FE_FE>\n</MADYMO>\n";
    return o.str();
}

struct Rig {
    Model model;
    mb::MbState mb;
    mb::RestraintState rs;
    contact::ContactState cs;
    fe::FeState fe;
    Coupling c;
    explicit Rig(Model m) : model(std::move(m)) {
        mb::init(model, mb);
        mb::init_restraints(model, mb, rs);
        contact::init_contacts(model, mb, rs, cs);
        fe::init(model.fe, model.functions, fe);
        init_coupling(model, mb, fe, c, model.control.time_step, &cs);
    }
};

Model compiled_text(const std::string& text) {
    occ::parser::Deck deck = occ::parser::read_deck_text(text, "bench.xml");
    occ::parser::DeckIndex ix(deck);
    return compile(ix);
}

Model compiled(int n, bool fe_fe) { return compiled_text(sheets_deck(n, fe_fe)); }

void BM_FeCycle(benchmark::State& bs) {
    const int n = static_cast<int>(bs.range(0));
    Rig r(compiled(n, true));
    const double dt = 0.5 * r.fe.dt_stable;
    for (auto _ : bs) fe::step(r.model.fe, r.model.functions, r.fe, dt);
    bs.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(r.model.fe_surfaces[1].nodes.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void contact_bench(benchmark::State& bs, Model model, std::size_t touching) {
    Rig r(std::move(model));
    const contact::BodyPath path{r.c.body_pos_prev, r.mb.body_pos, r.c.body_rot_prev, r.c.secant, 1e-5};
    const double dt = 0.5 * r.fe.dt_stable;
    const FeSurface& S = r.model.fe_surfaces[static_cast<std::size_t>(r.model.contacts[0].fe_slave)];
    contact::fe_contact_forces(r.model, path, 0, dt, r.fe, r.cs, {});   // the first: builds the search
    for (auto _ : bs) {
        contact::fe_contact_forces(r.model, path, 0, dt, r.fe, r.cs, {});
        contact::fe_contact_work(r.fe, r.cs, dt);
    }
    if (r.cs.fe_forced_node.size() < touching) bs.SkipWithError("not every slave node touches");
    bs.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(S.nodes.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

std::size_t sheet_nodes(int n) { return static_cast<std::size_t>((n + 1) * (n + 1)); }

void BM_FeFeContact(benchmark::State& bs) {
    const int n = static_cast<int>(bs.range(0));
    contact_bench(bs, compiled(n, true), sheet_nodes(n));
}
void BM_MbFeContact(benchmark::State& bs) {
    const int n = static_cast<int>(bs.range(0));
    contact_bench(bs, compiled(n, false), sheet_nodes(n));
}
void BM_FeFeSolids(benchmark::State& bs) {
    const int n = static_cast<int>(bs.range(0));
    contact_bench(bs, compiled_text(blocks_deck(n, bs.range(1) != 0)), sheet_nodes(n));   // the upper's bottom face
}

}  // namespace

BENCHMARK(BM_FeCycle)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FeFeContact)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MbFeContact)->Arg(30)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FeFeSolids)->Args({30, 0})->Args({30, 1})->Unit(benchmark::kMicrosecond);
