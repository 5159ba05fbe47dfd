#pragma once
// Writing an occusim run file as the run goes (layout: docs/hdf5-layout.md).
//
// Life of a writer:
//   1. construct (creates the file, /run with status "running"),
//   2. declare: add_time_history, declare_energy, declare_kinematics, set_mesh,
//      set_expected_samples; then start() (creates every dataset, allocates every
//      buffer, switches the file to SWMR writing; the first append starts it too),
//   3. in the time loop: append_time_history_sample, append_energy, append_kinematics
//      copy the caller's spans into block buffers; nothing allocates; HDF5 is called
//      only when the writer flushes (every 1 % of set_expected_samples, when a buffer
//      is full, or on flush()),
//   4. write_injury any time, then complete(stats) or fail(message, stats). A writer
//      destroyed before either (an exception unwinding the solver) marks the file
//      failed with "run did not finish".
// A process killed at any moment leaves a file holding every sample of its last
// flush (HDF5 SWMR; see docs/hdf5-layout.md for what a reader sees). An .xdmf file
// beside the .h5 is written on complete/fail when the mesh has nodes and elements.
//
// Errors: a file that cannot be created -> occ::UserError naming it; HDF5 failing
// during the run (disk full) -> occ::RunError naming the file and dataset; misuse
// (wrong span length, declaring after start) -> std::invalid_argument / logic_error.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace occ::output {

struct RunInfo {
    std::string deck;         // path of the deck
    std::string deck_sha256;  // sha256_file(deck) (output/sha256.hpp)
#ifdef OCC_VERSION
    std::string version = OCC_VERSION;
#else
    std::string version = "unknown";
#endif
};

struct RunStats {
    std::int64_t steps = 0;
    double dt_min = 0;  // s
    double dt_max = 0;  // s
    // Unset: the writer's own clock, from its construction to complete/fail.
    std::optional<double> wall_seconds;
};

// Elements of one type. Node order as XDMF/VTK expect it.
struct ElementBlock {
    std::string type;                        // hex8, penta6, tet4, quad4, tri3, bar2
    std::vector<std::int64_t> connectivity;  // [n_elements * nodes_per_element], 0-based node rows
    std::vector<std::int32_t> part;          // [n_elements], index into Mesh::part_names
    std::vector<std::int64_t> element_ids;   // [n_elements] deck ids, or empty
};

struct Mesh {
    std::vector<std::int64_t> node_ids;  // [n_nodes] deck ids, in node_coordinates' row order
    std::vector<std::string> part_names;
    std::vector<ElementBlock> blocks;    // blocks of one type are concatenated
};

class RunWriter {
public:
    static constexpr std::array<std::string_view, 6> standard_energy_kinds = {
        "kinetic", "internal", "hourglass", "contact", "external_work", "total"};

    // Creates (truncates) the file; removes a stale .xdmf beside it.
    RunWriter(std::string path, RunInfo info);
    ~RunWriter();
    RunWriter(RunWriter&&) noexcept;
    RunWriter& operator=(RunWriter&&) = delete;
    RunWriter(const RunWriter&) = delete;
    RunWriter& operator=(const RunWriter&) = delete;

    // --- declarations (before start) -------------------------------------------
    // An output /time_history/<name> [n, components.size()]. Returns the column of its
    // first component in the row given to append_time_history_sample.
    std::size_t add_time_history(std::string name, std::vector<std::string> components, std::string unit,
                                 std::string signal_type, std::string filter);
    // Energy kinds written after the six standard ones.
    void declare_energy(std::vector<std::string> extra_kinds);
    // n_nodes > 0 needs set_mesh with as many node ids (without declare_kinematics the
    // mesh's node count is used and there are no bodies).
    void declare_kinematics(std::vector<std::string> body_names, std::size_t n_nodes);
    void set_mesh(Mesh mesh);
    // A field sampled with the kinematics: float64 dataset `path` (absolute, e.g.
    // "/fe/STRESS/hex8/von_mises"; its groups are created, never inside /time_history,
    // /energy, /kinematics, /mesh, /run or /injury) of shape [m, rows] (components 0) or
    // [m, rows, components], one row per /kinematics/time entry, fill value NaN, with the
    // `unit` attribute and `attributes` (strings). Returns the offset of its rows * max(1,
    // components) values in the `fields` span of append_kinematics.
    std::size_t add_kinematics_field(std::string path, std::size_t rows, std::size_t components, std::string unit,
                                     std::vector<std::pair<std::string, std::string>> attributes = {});
    // A string attribute on a group of a declared field's path (e.g. "/fe/STRESS"), set at start.
    void set_group_attribute(std::string group, std::string name, std::string value);
    // Expected number of time-history samples: the writer flushes every 1 % of it.
    // May also be called after start().
    void set_expected_samples(std::size_t n);
    void start();

    // --- the time loop -------------------------------------------------------
    // row: time_history_columns() values, the outputs' components in declared order.
    void append_time_history_sample(double t, std::span<const double> row);
    // values: energy_kinds().size() values, J.
    void append_energy(double t, std::span<const double> values);
    // positions [n_bodies*3] m, quaternions [n_bodies*4] (w x y z), nodes [n_nodes*3] m,
    // fields: kinematics_field_values() values, the declared fields' in declaration order
    // (empty when none is declared).
    void append_kinematics(double t, std::span<const double> body_positions,
                           std::span<const double> body_quaternions, std::span<const double> node_coordinates,
                           std::span<const double> fields = {});
    void flush();

    // --- the end -------------------------------------------------------------
    // Kept in memory, written into /injury on complete/fail. The same name again replaces.
    void write_injury(std::string name, double value, std::string unit, std::optional<double> t1 = {},
                      std::optional<double> t2 = {});
    // complete() twice, or after fail(), is a logic_error; fail() after the end is ignored.
    void complete(const RunStats& stats = {});
    void fail(std::string_view message, const RunStats& stats = {});

    const std::string& path() const;
    std::size_t time_history_columns() const;
    std::size_t kinematics_field_values() const;
    const std::vector<std::string>& energy_kinds() const;
    // Time-history samples in the file as of the last flush.
    std::size_t flushed_samples() const;
    bool finished() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace occ::output
