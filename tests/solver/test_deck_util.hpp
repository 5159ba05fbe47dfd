#pragma once
// Helpers of the solver tests that run deck text through the whole pipeline (text -> Deck ->
// Model -> simulate -> HDF5 -> reader) or step a compiled model through the API.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "parser/index.hpp"
#include "parser/reader.hpp"
#include "solver/contact/contact.hpp"
#include "solver/mb/multibody.hpp"
#include "solver/mb/restraints.hpp"
#include "solver/model/compile.hpp"
#include "solver/simulation.hpp"

namespace occ::solver::testing {

// A deck from the body of its <MADYMO> element.
inline Model model_of(const std::string& body, const std::string& tag) {
    const std::string text = "<MADYMO>\n" + body + "\n</MADYMO>\n";
    parser::Deck deck = parser::read_deck_text(text, tag + ".xml");
    parser::DeckIndex ix(deck);
    return compile(ix);
}

struct DeckResult {
    output::RunFile file;
    RunResult result;
};

inline DeckResult run(const Model& model, const std::string& tag) {
    namespace fs = std::filesystem;
    fs::path out = fs::temp_directory_path() / ("occ_deck_" + tag + "_" + std::to_string(::getpid()) + ".h5");
    RunResult r;
    {
        output::RunWriter w(out.string(), output::RunInfo{tag, "0"});
        r = simulate(model, w, {});
    }
    return {output::RunFile(out.string()), r};
}

inline DeckResult run_deck(const std::string& body, const std::string& tag) { return run(model_of(body, tag), tag); }

inline double max_abs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

// The trapezoidal rule over sampled values (an impulse from a sampled force).
inline double trapezoid(const std::vector<double>& t, const std::vector<double>& y) {
    double s = 0;
    for (std::size_t i = 1; i < t.size(); ++i) s += 0.5 * (t[i] - t[i - 1]) * (y[i] + y[i - 1]);
    return s;
}

// The first sample from which |x| stays above `level` for `hold` samples (x.size() when never).
inline std::size_t onset_index(const std::vector<double>& x, double level, int hold = 3) {
    for (std::size_t i = 0; i + static_cast<std::size_t>(hold) <= x.size(); ++i) {
        bool above = true;
        for (int k = 0; k < hold; ++k) above = above && std::abs(x[i + static_cast<std::size_t>(k)]) > level;
        if (above) return i;
    }
    return x.size();
}

// Its time (1e9: never).
inline double onset(const std::vector<double>& t, const std::vector<double>& x, double level, int hold = 3) {
    const std::size_t i = onset_index(x, level, hold);
    return i < x.size() ? t[i] : 1e9;
}

// The extreme y of a part's nodes at the start (the load cases strike the dummy's left side,
// +y), moved out by half a shell's or membrane's thickness: its contact face. outer: the
// largest y (the dummy's side), else the smallest (an impactor's struck face). Throws when the
// model has no such part.
inline double face_y(const Model& m, const std::string& part, bool outer) {
    double y = outer ? -1e9 : 1e9, half = 0;
    bool found = false;
    for (const auto& b : m.fe.blocks) {
        const auto& p = m.fe.parts[static_cast<std::size_t>(b.part)];
        if (p.name != part) continue;
        found = true;
        const bool sheet = b.formulation == fe::Formulation::Shell4 || b.formulation == fe::Formulation::Shell3 ||
                           b.formulation == fe::Formulation::Membrane4 || b.formulation == fe::Formulation::Membrane3;
        if (sheet) half = 0.5 * m.fe.properties[static_cast<std::size_t>(p.property)].thickness;
        for (int n : b.nodes) {
            const double yn = m.fe.x0[3 * static_cast<std::size_t>(n) + 1];
            y = outer ? std::max(y, yn) : std::min(y, yn);
        }
    }
    if (!found) throw std::runtime_error("face_y: no part " + part);
    return outer ? y + half : y - half;
}

// A part's height range (z of its nodes) at the start. Throws when the model has no such part.
inline std::pair<double, double> z_range(const Model& m, const std::string& part) {
    double lo = 1e9, hi = -1e9;
    for (const auto& b : m.fe.blocks)
        if (m.fe.parts[static_cast<std::size_t>(b.part)].name == part)
            for (int n : b.nodes) {
                const double z = m.fe.x0[3 * static_cast<std::size_t>(n) + 2];
                lo = std::min(lo, z), hi = std::max(hi, z);
            }
    if (lo > hi) throw std::runtime_error("z_range: no part " + part);
    return {lo, hi};
}

// A file's whole text (a deck to edit before compiling it).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream o;
    o << f.rdbuf();
    return o.str();
}

// A FUNCTION.XY as deck text; rows "x y\n x y\n".
inline std::string function(const std::string& name, const std::string& rows) {
    return "  <FUNCTION.XY NAME=\"" + name + "\"><TABLE TYPE=\"XY_PAIR\">| XI YI |\n" + rows + "</TABLE></FUNCTION.XY>\n";
}
inline std::string constant(const std::string& name, double value) {
    char rows[128];
    std::snprintf(rows, sizeof rows, "0 %.17g\n 1 %.17g\n", value, value);
    return function(name, rows);
}
inline std::string linear(const std::string& name, double slope) {
    char rows[128];
    std::snprintf(rows, sizeof rows, "0 0\n 1 %.17g\n", slope);
    return function(name, rows);
}

// A model stepped through the API with its restraints, point loads and contacts (the run
// loop of simulation.cpp).
struct Stepper {
    Model model;
    mb::MbState st;
    mb::RestraintState rs;
    contact::ContactState cs;
    explicit Stepper(Model m) : model(std::move(m)) {
        mb::init(model, st);
        mb::init_restraints(model, st, rs);
        contact::init_contacts(model, st, rs, cs);
    }
    Stepper(const Stepper&) = delete;   // rs and cs are pointed at by the state's hook
    void step(double dt) {
        mb::clear_loads(st);
        contact::step_with_contacts(model, st, rs, cs, dt);
    }
    int body(const std::string& path) const {
        for (size_t b = 0; b < model.bodies.size(); ++b)
            if (model.bodies[b].name == path) return static_cast<int>(b);
        return -1;
    }
    int joint(const std::string& path) const {
        for (size_t j = 0; j < model.joints.size(); ++j)
            if (model.joints[j].name == path) return static_cast<int>(j);
        return -1;
    }
    int restraint(const std::string& path) const {
        for (size_t r = 0; r < model.restraints.size(); ++r)
            if (model.restraints[r].name == path) return static_cast<int>(r);
        return -1;
    }
    // Kinetic plus gravitational potential energy (constant field).
    double mechanical() const { return st.energy.kinetic + st.energy.potential; }
};

}  // namespace occ::solver::testing
