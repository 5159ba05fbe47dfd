#pragma once
// Shared by the hybrid-model tests: a deck written to a temporary folder, and the run loop of
// solver/simulation.cpp (multibody step, then the FE models' cycles) kept here so the tests
// can look at the state between steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "solver/coupling.hpp"
#include "solver/fe/fe.hpp"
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

struct HybridRun {
    occ::solver::Model model;
    occ::solver::mb::MbState mb;
    occ::solver::mb::RestraintState rs;
    occ::solver::fe::FeState fe;
    occ::solver::Coupling c;
    explicit HybridRun(occ::solver::Model m, int threads = 1) : model(std::move(m)) {
        namespace s = occ::solver;
        s::mb::init(model, mb);
        s::mb::init_restraints(model, mb, rs);
        fe.threads = threads;
        s::fe::init(model.fe, model.functions, fe);
        s::init_coupling(model, mb, fe, c, model.control.time_step);
    }
    explicit HybridRun(const std::string& path, int threads = 1) : HybridRun(occ::solver::compile_file(path), threads) {}
    // One multibody step and its FE cycles; returns the most cycles an FE model ran.
    int step() {
        namespace s = occ::solver;
        const double h = model.control.time_step;
        s::mb::clear_loads(mb);
        s::apply_support_loads(model, mb, c);
        s::mb::step_with_restraints(model, mb, rs, h);
        const int k = s::advance_fe(model, mb, fe, c, h).cycles_max;
        EXPECT_FALSE(fe.failed) << fe.failure;
        return k;
    }
};

}  // namespace occ_test
