#pragma once
// Shared by the hybrid-model tests: a deck written to a temporary folder, and the run loop of
// solver/simulation.cpp (multibody step, then the FE models' cycles) kept here so the tests
// can look at the state between steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "solver/contact/contact.hpp"
#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
#include "solver/fe/mesh_tools.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/compile.hpp"
#include "support/verification.hpp"

namespace occ_test {

// `text` as <temp>/occ_hybrid_<pid>_<test>/<name>, removed with the object.
struct TempDeck {
    std::filesystem::path dir;
    std::string path;
    explicit TempDeck(const std::string& text, const std::string& name = "deck.xml") {
        dir = std::filesystem::temp_directory_path() / ("occ_hybrid_" + std::to_string(::getpid()) + "_" + current_test());
        std::filesystem::create_directories(dir);
        path = (dir / name).string();
        std::ofstream(path) << text;
    }
    ~TempDeck() { std::filesystem::remove_all(dir); }
};

// The node table and one HEXA8 table of a box mesh (node and element ids from 1); `part` per
// element its PART id (empty: all 1).
inline std::string box_tables(const occ::solver::fe::BoxMesh& mesh, const std::vector<int>& part = {}) {
    std::ostringstream o;
    o.precision(17);
    o << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    for (int i = 0; i < mesh.node_count(); ++i)
        o << "      " << i + 1 << " " << mesh.x[3 * i] << " " << mesh.x[3 * i + 1] << " " << mesh.x[3 * i + 2] << "\n";
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
    for (std::size_t e = 0; e < mesh.hexa.size() / 8; ++e) {
        o << "      " << e + 1 << " " << (part.empty() ? 1 : part[e]);
        for (int k = 0; k < 8; ++k) o << " " << mesh.hexa[8 * e + k] + 1;
        o << "\n";
    }
    o << "      ]]></TABLE>\n";
    return o.str();
}

// The node and HEXA8 tables of several box meshes in one FE model: their nodes numbered one
// after the other, mesh i's elements in PART i + 1.
inline std::string boxes_tables(const std::vector<occ::solver::fe::BoxMesh>& meshes) {
    std::ostringstream o;
    o.precision(17);
    o << "      <TABLE TYPE=\"COORDINATE.CARTESIAN\"><![CDATA[\n      | ID X Y Z |\n";
    int first = 0;
    for (const auto& mesh : meshes) {
        for (int i = 0; i < mesh.node_count(); ++i)
            o << "      " << first + i + 1 << " " << mesh.x[3 * i] << " " << mesh.x[3 * i + 1] << " " << mesh.x[3 * i + 2] << "\n";
        first += mesh.node_count();
    }
    o << "      ]]></TABLE>\n      <TABLE TYPE=\"ELEMENT.HEXA8\"><![CDATA[\n      | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
    first = 0;
    std::size_t id = 0;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        for (std::size_t e = 0; e < meshes[m].hexa.size() / 8; ++e) {
            o << "      " << ++id << " " << m + 1;
            for (int k = 0; k < 8; ++k) o << " " << meshes[m].hexa[8 * e + k] + 1 + first;
            o << "\n";
        }
        first += meshes[m].node_count();
    }
    o << "      ]]></TABLE>\n";
    return o.str();
}

struct HybridRun {
    occ::solver::Model model;
    occ::solver::mb::MbState mb;
    occ::solver::mb::RestraintState rs;
    occ::solver::fe::FeState fe;
    occ::solver::Coupling c;
    occ::solver::contact::ContactState cs;   // the hook points at it: a HybridRun never moves
    explicit HybridRun(occ::solver::Model m, int threads = 1) : model(std::move(m)) {
        namespace s = occ::solver;
        s::mb::init(model, mb);
        s::mb::init_restraints(model, mb, rs);
        s::contact::init_contacts(model, mb, rs, cs);
        fe.threads = threads;
        s::fe::init(model.fe, model.functions, fe);
        s::init_coupling(model, mb, fe, c, model.control.time_step, &cs);
    }
    HybridRun(const HybridRun&) = delete;
    HybridRun& operator=(const HybridRun&) = delete;
    explicit HybridRun(const std::string& path, int threads = 1) : HybridRun(occ::solver::compile_file(path), threads) {}
    // One multibody step and its FE cycles; returns the most cycles an FE model ran.
    int step() {
        namespace s = occ::solver;
        const double h = model.control.time_step;
        s::mb::clear_loads(mb);
        s::apply_support_loads(model, mb, c);
        s::contact::step_with_contacts(model, mb, rs, cs, h);
        const int k = s::advance_fe(model, mb, fe, c, h, &cs).cycles_max;
        EXPECT_FALSE(fe.failed) << fe.failure;
        return k;
    }
};

}  // namespace occ_test
