#pragma once
// Reading an occusim run file (the HDF5 layout of docs/hdf5-layout.md).
//
//   occ::output::RunFile f("run.h5");
//   if (f.run().status != "completed") ...
//   auto s = f.series("HEAD_ACC", "RES");        // s.time, s.values
//   for (const auto& th : f.time_histories()) ...   // name, components, unit, signal_type, filter
//
// Every error (no such file, not HDF5, a missing group, dataset, output or component)
// is an occ::UserError whose message names the file and the object; HDF5 never prints.
// A file whose writer is still running, or was killed, is opened in SWMR-read mode
// (opened_swmr()); it holds every sample of the writer's last flush.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace occ::output {

// The attributes of /run.
struct RunAttributes {
    std::string version;
    std::string deck;         // path of the deck as given to the solver
    std::string deck_sha256;  // 64 hex digits
    std::string status;       // "running", "completed" or "failed"
    std::string message;      // why the run failed; empty otherwise
    double wall_seconds = 0;
    std::int64_t steps = 0;
    double dt_min = 0;
    double dt_max = 0;
};

// One /time_history/<NAME> dataset.
struct TimeHistoryInfo {
    std::string name;
    std::vector<std::string> components;  // the "components" attribute split at spaces
    std::string unit;
    std::string signal_type;
    std::string filter;
};

// One /injury/<NAME> value.
struct Injury {
    std::string name;
    double value = 0;
    std::string unit;
    std::optional<double> t1, t2;  // the window, where the criterion has one
};

struct Series {
    std::vector<double> time;    // s
    std::vector<double> values;  // in the output's unit
};

// One /mesh/<type> group.
struct MeshBlockInfo {
    std::string type;  // hex8, penta6, tet4, quad4, tri3, bar2
    std::size_t n_elements = 0;
    std::size_t nodes_per_element = 0;
};

class RunFile {
public:
    explicit RunFile(const std::string& path);
    ~RunFile();
    RunFile(RunFile&&) noexcept;
    RunFile& operator=(RunFile&&) noexcept;
    RunFile(const RunFile&) = delete;
    RunFile& operator=(const RunFile&) = delete;

    const std::string& path() const;
    // True when the file was still marked open by a writer (running, or killed) and
    // was therefore opened in HDF5's SWMR-read mode.
    bool opened_swmr() const;

    const RunAttributes& run() const;

    // Time histories, in the order the writer declared them.
    const std::vector<TimeHistoryInfo>& time_histories() const;
    // UserError naming the file and the closest output names when there is none.
    const TimeHistoryInfo& time_history(std::string_view name) const;
    std::size_t samples() const;   // length of /time_history/time
    std::vector<double> time() const;
    std::vector<double> component(std::string_view output, std::string_view component) const;
    std::vector<double> component(std::string_view output, std::size_t index) const;
    Series series(std::string_view output, std::string_view component) const;

    std::vector<Injury> injuries() const;

    // Energy kinds in the order written (kinetic, internal, hourglass, contact,
    // external_work, total, then any others).
    std::vector<std::string> energy_kinds() const;
    std::vector<double> energy_time() const;
    std::vector<double> energy(std::string_view kind) const;

    // Kinematics and mesh. Frames are /kinematics/time's entries; read the arrays with
    // read_doubles("/kinematics/body_position") etc. (row-major, shape()).
    std::vector<double> kinematics_time() const;
    std::vector<std::string> body_names() const;
    std::size_t n_nodes() const;
    std::vector<std::string> part_names() const;
    std::vector<MeshBlockInfo> mesh_blocks() const;

    // Any dataset by its path, whole, row-major (after a crash a data set may hold
    // more rows than its time vector: read the time vector's length of them).
    std::vector<std::size_t> shape(std::string_view dataset) const;
    std::vector<double> read_doubles(std::string_view dataset) const;
    std::vector<std::int64_t> read_ints(std::string_view dataset) const;
    std::vector<std::string> read_strings(std::string_view dataset) const;
    bool exists(std::string_view object) const;
    // The members of a group, in creation order: name, and whether it is a dataset (else a
    // group). UserError naming the file when there is no such group.
    struct Member {
        std::string name;
        bool dataset = false;
    };
    std::vector<Member> members(std::string_view group) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Makes a run file whose writer was killed (status still "running") openable by
// readers that do not use SWMR (h5py without swmr=True, h5dump, ParaView): clears the
// "open for writing" flags HDF5 keeps in the superblock, like `h5clear -s`. Use it only
// when the writer is gone. UserError naming the file when it fails.
void recover_run_file(const std::string& path);

namespace detail {
// HDF5 plumbing shared by the writer and the reader. HDF5 (serial build) is not
// thread-safe: every call into it holds this lock, which also makes sure HDF5's
// automatic error printing is off.
class Hdf5Lock {
public:
    Hdf5Lock();
    ~Hdf5Lock();
    Hdf5Lock(const Hdf5Lock&) = delete;
    Hdf5Lock& operator=(const Hdf5Lock&) = delete;
};
// The current HDF5 error stack as one line (most specific error first); clears it.
std::string hdf5_error();
// Levenshtein-closest names (case-insensitive), at most `count`, as "'a', 'b'".
std::string closest_names(std::string_view name, const std::vector<std::string>& names, std::size_t count = 3);
}  // namespace detail

}  // namespace occ::output
