#pragma once
// One run of a compiled deck to a temporary HDF5 file, read back (the DoTSID load-case tests:
// test_dotsid_ebs.cpp, test_dotsid_vehicle.cpp). The file is removed once the reader is gone.
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "solver/simulation.hpp"

namespace occ_test {

struct DeckRunFile {
    occ::solver::RunResult result;
    std::unique_ptr<occ::output::RunFile> file;
    std::shared_ptr<void> cleanup;   // removes the run's file once `file` has closed it
};

// Runs `model` (compiled from `deck_path`) to `end_time`, writing
// <tmp>/occ_<prefix>_<label>_<pid>.h5; prints the CPU time it took.
inline DeckRunFile run_deck_to_file(const occ::solver::Model& model, const std::string& deck_path, const std::string& prefix,
                                    const std::string& label, double end_time) {
    namespace fs = std::filesystem;
    std::string stem = label;
    for (char& c : stem)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    const fs::path out = fs::temp_directory_path() / ("occ_" + prefix + "_" + stem + "_" + std::to_string(::getpid()) + ".h5");
    DeckRunFile r;
    const auto t0 = std::clock();
    {
        occ::output::RunWriter w(out.string(), occ::output::RunInfo{deck_path, "0"});
        occ::solver::RunOptions o;
        o.end_time = end_time;
        r.result = occ::solver::simulate(model, w, o);
    }
    std::printf("%s: %.1f s of CPU, %lld steps\n", label.c_str(), double(std::clock() - t0) / CLOCKS_PER_SEC,
                static_cast<long long>(r.result.steps));
    r.cleanup = std::shared_ptr<void>(nullptr, [out](void*) { fs::remove(out); });
    r.file = std::make_unique<occ::output::RunFile>(out.string());
    return r;
}

}  // namespace occ_test
