#include "output/h5_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "common/error.hpp"
#include "output/h5_reader.hpp"
#include "output/xdmf.hpp"

namespace occ::output {
namespace {

using detail::Hdf5Lock;
using detail::hdf5_error;

constexpr std::size_t buffer_bytes = std::size_t(16) << 20;  // per stream
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct ElementType {
    std::string_view name;
    std::size_t nodes;
};
constexpr std::array<ElementType, 6> element_types = {
    {{"hex8", 8}, {"penta6", 6}, {"tet4", 4}, {"quad4", 4}, {"tri3", 3}, {"bar2", 2}}};

std::size_t nodes_per_element(const std::string& type) {
    for (const auto& e : element_types)
        if (e.name == type) return e.nodes;
    throw std::invalid_argument("RunWriter::set_mesh: unknown element type '" + type +
                                "' (known: hex8 penta6 tet4 quad4 tri3 bar2)");
}

void check_name(const std::string& name, const char* what) {
    if (name.empty()) throw UserError(std::string("run file: a ") + what + " has an empty name");
    if (name.find('/') != std::string::npos)
        throw UserError(std::string("run file: ") + what + " name '" + name +
                        "' contains '/', which HDF5 reads as a group separator; rename it");
    if (name == "." || name == "time")
        throw UserError(std::string("run file: ") + what + " name '" + name + "' is reserved; rename it");
}

// Rows of a buffer of about buffer_bytes.
std::size_t clamp_rows(std::size_t row_bytes, std::size_t lo, std::size_t hi) {
    return std::clamp(buffer_bytes / std::max<std::size_t>(row_bytes, 1), lo, hi);
}
// Rows of a chunk of about 16 KiB: small enough for short runs, large enough that
// the chunk index stays small for long ones.
hsize_t chunk_rows(std::size_t row_bytes) {
    return std::clamp<hsize_t>(hsize_t(16384 / std::max<std::size_t>(row_bytes, 1)), 1, 4096);
}

// Owns an HDF5 identifier (closes it when it goes).
struct Own {
    hid_t id = -1;
    Own() = default;
    explicit Own(hid_t i) : id(i) {}
    Own(Own&& o) noexcept : id(o.id) { o.id = -1; }
    Own& operator=(Own&&) = delete;
    Own(const Own&) = delete;
    ~Own() {
        if (id >= 0) H5Idec_ref(id);
    }
};

// A dataset the writer appends to, with its path for error messages.
struct Dset {
    hid_t id = -1;
    std::string name;
};

// Samples buffered since the last flush, for one time base.
struct Stream {
    std::size_t cap = 0;        // rows the buffers hold
    std::size_t pending = 0;    // rows buffered
    std::size_t committed = 0;  // rows in the file
    std::vector<double> time;   // [cap]
    Dset time_d;
};

struct Output {
    std::string name;
    std::vector<std::string> components;
    std::string unit, signal_type, filter;
    std::size_t offset = 0;
    Dset d;
};

// A dataset sampled with the kinematics (add_kinematics_field).
struct Field {
    std::string path;
    std::size_t rows = 0, components = 0;   // [m, rows] when components == 0
    std::string unit;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::size_t offset = 0;                 // in a kinematics field row
    std::size_t values() const { return rows * std::max<std::size_t>(components, 1); }
    Dset d;
};

struct GroupAttribute {
    std::string group, name, value;
};

struct PendingInjury {
    std::string name;
    double value;
    std::string unit;
    std::optional<double> t1, t2;
};

}  // namespace

struct RunWriter::Impl {
    enum class State { setup, started, finished };
    std::string path;
    RunInfo info;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    State state = State::setup;
    bool io_failed = false;
    hid_t file = -1;

    std::vector<Output> outputs;
    std::size_t th_cols = 0;
    Stream th;
    std::vector<double> th_buf;  // [cap][th_cols]
    std::size_t flush_every = 0;  // time-history samples; 0: only when a buffer is full

    std::vector<std::string> energy_kinds{standard_energy_kinds.begin(), standard_energy_kinds.end()};
    Stream en;
    std::vector<double> en_buf;  // [cap][kinds]
    std::vector<Dset> en_d;

    std::vector<std::string> body_names;
    std::size_t n_nodes = 0;
    bool kinematics_declared = false;
    Stream kin;
    std::vector<double> kin_pos, kin_quat, kin_nodes;  // [cap][nb*3], [cap][nb*4], [cap][nn*3]
    Dset pos_d, quat_d, nodes_d;
    std::vector<Field> fields;
    std::size_t field_values = 0;
    std::vector<double> kin_fields;                    // [cap][field_values]
    std::vector<GroupAttribute> group_attributes;

    std::optional<Mesh> mesh;
    std::vector<PendingInjury> injuries;

    // --- HDF5 helpers ----------------------------------------------------------
    // Every check reads HDF5's error stack at once: the next HDF5 call (even a close)
    // clears it. Objects are released by Own, after the message is built.
    [[noreturn]] void io_error(const std::string& what) {
        io_failed = true;
        throw RunError("writing run file '" + path + "' failed: " + what + ": " + hdf5_error());
    }
    void check(herr_t r, const std::string& what) {
        if (r < 0) io_error(what);
    }
    // The flush path: no string is built unless HDF5 failed.
    void check(herr_t r, const char* what, const std::string& name) {
        if (r < 0) io_error(std::string(what) + " " + name);
    }
    hid_t check_id(hid_t id, const std::string& what) {
        if (id < 0) io_error(what);
        return id;
    }

    static Own string_type() {
        Own t(H5Tcopy(H5T_C_S1));
        H5Tset_size(t.id, H5T_VARIABLE);
        H5Tset_cset(t.id, H5T_CSET_UTF8);
        return t;
    }

    void attr(hid_t obj, const char* name, hid_t mem_type, hid_t file_type, const void* value,
              const std::string& where) {
        const htri_t exists = H5Aexists(obj, name);
        if (exists > 0) check(H5Adelete(obj, name), "replacing attribute " + where + "@" + name);
        Own space(H5Screate(H5S_SCALAR));
        Own a(check_id(H5Acreate2(obj, name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT),
                       "creating attribute " + where + "@" + name));
        check(H5Awrite(a.id, mem_type, value), "writing attribute " + where + "@" + name);
    }
    void attr(hid_t obj, const char* name, const std::string& value, const std::string& where) {
        const Own t = string_type();
        const char* p = value.c_str();
        attr(obj, name, t.id, t.id, &p, where);
    }
    void attr(hid_t obj, const char* name, double value, const std::string& where) {
        attr(obj, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value, where);
    }
    void attr(hid_t obj, const char* name, std::int64_t value, const std::string& where) {
        attr(obj, name, H5T_NATIVE_INT64, H5T_STD_I64LE, &value, where);
    }

    // A group whose members list in creation order (the declared order of outputs).
    Own group(const char* name) {
        Own gcpl(H5Pcreate(H5P_GROUP_CREATE));
        H5Pset_link_creation_order(gcpl.id, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
        return Own(check_id(H5Gcreate2(file, name, H5P_DEFAULT, gcpl.id, H5P_DEFAULT),
                            std::string("creating group ") + name));
    }

    // The group at an absolute path, created (with its parents, members in creation order)
    // when missing.
    Own ensure_group(const std::string& where) {
        std::size_t at = 1;
        for (;;) {
            const std::size_t slash = where.find('/', at);
            const std::string prefix = where.substr(0, slash);
            const htri_t exists = H5Lexists(file, prefix.c_str(), H5P_DEFAULT);
            if (exists < 0) io_error("looking up " + prefix);
            if (exists == 0) (void)group(prefix.c_str());
            if (slash == std::string::npos) break;
            at = slash + 1;
        }
        return Own(check_id(H5Gopen2(file, where.c_str(), H5P_DEFAULT), "opening group " + where));
    }

    // Appends `rows` rows of one field from the row-major [rows][field_values] buffer (its
    // values at columns [f.offset, f.offset + f.values())) to its dataset, which has `old` rows.
    void append_field(const Field& f, hsize_t old, hsize_t rows) {
        const hsize_t dims[3] = {old + rows, hsize_t(f.rows), hsize_t(f.components)};
        check(H5Dset_extent(f.d.id, dims), "extending", f.d.name);
        if (rows == 0) return;
        const hsize_t fstart[3] = {old, 0, 0}, fcount[3] = {rows, hsize_t(f.rows), hsize_t(f.components)};
        const hsize_t mdims[2] = {rows, hsize_t(field_values)}, mstart[2] = {0, hsize_t(f.offset)},
                      mcount[2] = {rows, hsize_t(f.values())};
        Own fs(H5Dget_space(f.d.id));
        Own ms(H5Screate_simple(2, mdims, nullptr));
        check(H5Sselect_hyperslab(fs.id, H5S_SELECT_SET, fstart, nullptr, fcount, nullptr), "selecting in", f.d.name);
        check(H5Sselect_hyperslab(ms.id, H5S_SELECT_SET, mstart, nullptr, mcount, nullptr), "selecting in", f.d.name);
        check(H5Dwrite(f.d.id, H5T_NATIVE_DOUBLE, ms.id, fs.id, H5P_DEFAULT, kin_fields.data()), "writing", f.d.name);
    }

    // An extendible float64 dataset of shape [0, inner...], chunked [rows_per_chunk, inner...].
    Dset extendible(hid_t loc, const std::string& where, const std::string& name, std::vector<hsize_t> inner,
                    hsize_t rows_per_chunk, const char* unit, hsize_t max_chunk_inner0 = 0) {
        const int rank = int(inner.size()) + 1;
        const auto n = static_cast<std::size_t>(rank);
        std::vector<hsize_t> dims(n, 0), maxdims(n, 0), chunk(n, 0);
        maxdims[0] = H5S_UNLIMITED;
        chunk[0] = std::max<hsize_t>(rows_per_chunk, 1);
        for (std::size_t i = 0; i < inner.size(); ++i) {
            dims[i + 1] = inner[i];
            maxdims[i + 1] = inner[i] > 0 ? inner[i] : H5S_UNLIMITED;  // chunk dims must be > 0
            chunk[i + 1] = std::max<hsize_t>(inner[i], 1);
        }
        if (max_chunk_inner0 > 0 && rank >= 2) chunk[1] = std::min(chunk[1], max_chunk_inner0);
        Own space(H5Screate_simple(rank, dims.data(), maxdims.data()));
        Own dcpl(H5Pcreate(H5P_DATASET_CREATE));
        H5Pset_chunk(dcpl.id, rank, chunk.data());
        H5Pset_fill_value(dcpl.id, H5T_NATIVE_DOUBLE, &nan);  // rows never written read NaN
        const std::string full = where + "/" + name;
        Dset d{check_id(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT),
                        "creating dataset " + full),
               full};
        if (unit) attr(d.id, "unit", std::string(unit), full);
        return d;
    }

    // A fixed dataset written once (mesh, names).
    void fixed(hid_t loc, const std::string& full, const char* name, hid_t file_type, hid_t mem_type,
               std::vector<hsize_t> dims, const void* data) {
        Own space(H5Screate_simple(int(dims.size()), dims.data(), nullptr));
        Own d(check_id(H5Dcreate2(loc, name, file_type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "creating dataset " + full));
        hsize_t n = 1;
        for (hsize_t x : dims) n *= x;
        if (n > 0) check(H5Dwrite(d.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing dataset " + full);
    }
    void fixed_strings(hid_t loc, const std::string& full, const char* name, const std::vector<std::string>& v) {
        std::vector<const char*> p;
        for (const auto& s : v) p.push_back(s.c_str());
        const Own t = string_type();
        fixed(loc, full, name, t.id, t.id, {hsize_t(v.size())}, p.data());
    }

    // Appends `rows` contiguous rows [rows, inner...] to d (which has `old` rows).
    void append_rows(const Dset& d, hsize_t old, hsize_t rows, hsize_t inner0, hsize_t inner1, int rank,
                     const double* buf) {
        hsize_t dims[3] = {old + rows, inner0, inner1};
        check(H5Dset_extent(d.id, dims), "extending", d.name);
        if (rows == 0 || (rank >= 2 && inner0 == 0) || (rank == 3 && inner1 == 0)) return;
        const hsize_t start[3] = {old, 0, 0};
        const hsize_t count[3] = {rows, inner0, inner1};
        Own fs(H5Dget_space(d.id));
        Own ms(H5Screate_simple(rank, count, nullptr));
        check(H5Sselect_hyperslab(fs.id, H5S_SELECT_SET, start, nullptr, count, nullptr), "selecting in", d.name);
        check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, ms.id, fs.id, H5P_DEFAULT, buf), "writing", d.name);
    }

    // Appends columns [col, col+k) of a row-major [rows][stride] buffer to d, which is
    // [old, k], or [old] when k = 1 (an energy).
    void append_columns(const Dset& d, hsize_t old, hsize_t rows, hsize_t k, const double* buf, hsize_t stride,
                        hsize_t col) {
        const hsize_t dims[2] = {old + rows, k};
        check(H5Dset_extent(d.id, dims), "extending", d.name);
        if (rows == 0 || k == 0) return;
        const hsize_t fstart[2] = {old, 0}, fcount[2] = {rows, k};
        const hsize_t mdims[2] = {rows, stride}, mstart[2] = {0, col}, mcount[2] = {rows, k};
        Own fs(H5Dget_space(d.id));
        Own ms(H5Screate_simple(2, mdims, nullptr));
        check(H5Sselect_hyperslab(fs.id, H5S_SELECT_SET, fstart, nullptr, fcount, nullptr), "selecting in", d.name);
        check(H5Sselect_hyperslab(ms.id, H5S_SELECT_SET, mstart, nullptr, mcount, nullptr), "selecting in", d.name);
        check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, ms.id, fs.id, H5P_DEFAULT, buf), "writing", d.name);
    }

    // --- life cycle -------------------------------------------------------------
    void write_run_attributes(hid_t run, const std::string& status, const std::string& message,
                              const RunStats& stats) {
        attr(run, "version", info.version, "/run");
        attr(run, "deck", info.deck, "/run");
        attr(run, "deck_sha256", info.deck_sha256, "/run");
        attr(run, "status", status, "/run");
        attr(run, "message", message, "/run");
        const double wall = stats.wall_seconds
                                ? *stats.wall_seconds
                                : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        attr(run, "wall_seconds", wall, "/run");
        attr(run, "steps", std::int64_t(stats.steps), "/run");
        attr(run, "dt_min", stats.dt_min, "/run");
        attr(run, "dt_max", stats.dt_max, "/run");
        attr(run, "layout_version", std::int64_t(1), "/run");
    }

    static Own file_access() {
        Own fapl(H5Pcreate(H5P_FILE_ACCESS));
        // The 1.10 format (superblock v3) that SWMR needs, and no newer: HDF5 1.10
        // readers (h5py 3.7 on Debian 12) must open the file.
        H5Pset_libver_bounds(fapl.id, H5F_LIBVER_V110, H5F_LIBVER_V110);
        // Lock where the file system can; where it cannot (some network file
        // systems) carry on unlocked instead of failing.
        H5Pset_file_locking(fapl.id, true, true);
        return fapl;
    }

    void create() {
        const Own fapl = file_access();
        file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
        if (file < 0) throw UserError("cannot create run file '" + path + "': " + hdf5_error());
        try {
            const Own run = group("/run");
            write_run_attributes(run.id, "running", "", RunStats{0, 0, 0, 0.0});
        } catch (const RunError& e) {
            H5Fclose(file);
            file = -1;
            throw UserError(std::string("cannot create run file: ") + e.what());
        }
    }

    void require_setup(const char* what) const {
        if (state != State::setup)
            throw std::logic_error(std::string("RunWriter::") + what + " after start() (file '" + path + "')");
    }

    void start() {
        if (state != State::setup) return;
        if (mesh && !mesh->node_ids.empty()) {
            if (!kinematics_declared) n_nodes = mesh->node_ids.size();
            if (mesh->node_ids.size() != n_nodes)
                throw std::invalid_argument("RunWriter: the mesh has " + std::to_string(mesh->node_ids.size()) +
                                            " nodes but declare_kinematics said " + std::to_string(n_nodes));
        }
        if (n_nodes > 0 && (!mesh || mesh->node_ids.size() != n_nodes))
            throw std::invalid_argument("RunWriter: declare_kinematics gave " + std::to_string(n_nodes) +
                                        " nodes but set_mesh gave no node ids for them");
        const std::size_t nb = body_names.size();

        // /time_history
        {
            const Own grp = group("/time_history");
            const hid_t g = grp.id;
            th.cap = clamp_rows(8 * (th_cols + 1), 16, 4096);
            th.time_d = extendible(g, "/time_history", "time", {}, chunk_rows(8), "s");
            for (auto& o : outputs) {
                const std::size_t k = o.components.size();
                o.d = extendible(g, "/time_history", o.name, {hsize_t(k)}, chunk_rows(8 * k), nullptr);
                std::string comps;
                for (const auto& c : o.components) comps += (comps.empty() ? "" : " ") + c;
                attr(o.d.id, "components", comps, o.d.name);
                attr(o.d.id, "unit", o.unit, o.d.name);
                attr(o.d.id, "signal_type", o.signal_type, o.d.name);
                attr(o.d.id, "filter", o.filter, o.d.name);
            }
        }
        // /energy
        {
            const Own grp = group("/energy");
            const hid_t g = grp.id;
            en.cap = clamp_rows(8 * (energy_kinds.size() + 1), 16, 4096);
            en.time_d = extendible(g, "/energy", "time", {}, chunk_rows(8), "s");
            for (const auto& k : energy_kinds) en_d.push_back(extendible(g, "/energy", k, {}, chunk_rows(8), "J"));
        }
        // /kinematics
        {
            const Own grp = group("/kinematics");
            const hid_t g = grp.id;
            kin.cap = clamp_rows(8 * (nb * 7 + n_nodes * 3 + field_values + 1), 1, 1024);
            kin.time_d = extendible(g, "/kinematics", "time", {}, 256, "s");
            const hsize_t brows = chunk_rows(8 * 4 * std::max<std::size_t>(nb, 1));
            pos_d = extendible(g, "/kinematics", "body_position", {hsize_t(nb), 3}, brows, "m");
            quat_d = extendible(g, "/kinematics", "body_orientation", {hsize_t(nb), 4}, brows, "1");
            attr(quat_d.id, "convention", std::string("quaternion w x y z, body to global"), quat_d.name);
            // One frame per chunk row, at most 32768 nodes (768 KiB, inside HDF5's 1 MiB chunk cache).
            nodes_d = extendible(g, "/kinematics", "node_coordinates", {hsize_t(n_nodes), 3}, 1, "m", 32768);
            fixed_strings(g, "/kinematics/body_names", "body_names", body_names);
        }
        // /mesh
        {
            const Own grp = group("/mesh");
            const hid_t g = grp.id;
            const std::vector<std::int64_t> no_ids;
            const auto& ids = mesh ? mesh->node_ids : no_ids;
            fixed(g, "/mesh/node_ids", "node_ids", H5T_STD_I64LE, H5T_NATIVE_INT64, {hsize_t(ids.size())},
                  ids.data());
            fixed_strings(g, "/mesh/part_names", "part_names", mesh ? mesh->part_names : std::vector<std::string>{});
            if (mesh) {
                // Blocks of one type go together, in order of first appearance.
                std::vector<std::string> types;
                for (const auto& b : mesh->blocks)
                    if (std::find(types.begin(), types.end(), b.type) == types.end()) types.push_back(b.type);
                for (const auto& type : types) {
                    const std::size_t npe = nodes_per_element(type);
                    std::vector<std::int64_t> conn, eids;
                    std::vector<std::int32_t> part;
                    for (const auto& b : mesh->blocks) {
                        if (b.type != type) continue;
                        conn.insert(conn.end(), b.connectivity.begin(), b.connectivity.end());
                        part.insert(part.end(), b.part.begin(), b.part.end());
                        eids.insert(eids.end(), b.element_ids.begin(), b.element_ids.end());
                    }
                    const hsize_t ne = part.size();
                    const std::string where = "/mesh/" + type;
                    const Own tg(check_id(H5Gcreate2(g, type.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                          "creating group " + where));
                    fixed(tg.id, where + "/connectivity", "connectivity", H5T_STD_I64LE, H5T_NATIVE_INT64,
                          {ne, hsize_t(npe)}, conn.data());
                    fixed(tg.id, where + "/part", "part", H5T_STD_I32LE, H5T_NATIVE_INT32, {ne}, part.data());
                    if (eids.size() == ne)
                        fixed(tg.id, where + "/element_ids", "element_ids", H5T_STD_I64LE, H5T_NATIVE_INT64, {ne},
                              eids.data());
                }
            }
        }
        group("/injury");  // filled on complete/fail
        // Fields sampled with the kinematics (e.g. /fe/<OUTPUT>/<type>/stress).
        for (auto& fd : fields) {
            const std::size_t slash = fd.path.rfind('/');
            const std::string parent = fd.path.substr(0, slash), leaf = fd.path.substr(slash + 1);
            const Own g = ensure_group(parent);
            std::vector<hsize_t> inner{hsize_t(fd.rows)};
            if (fd.components > 0) inner.push_back(hsize_t(fd.components));
            fd.d = extendible(g.id, parent, leaf, inner, chunk_rows(8 * fd.values()), fd.unit.c_str(), 32768);
            for (const auto& [name, value] : fd.attributes) attr(fd.d.id, name.c_str(), value, fd.d.name);
        }
        for (const auto& ga : group_attributes) {
            const Own g = ensure_group(ga.group);
            attr(g.id, ga.name.c_str(), ga.value, ga.group);
        }

        th.time.assign(th.cap, 0.0);
        th_buf.assign(th.cap * th_cols, 0.0);
        en.time.assign(en.cap, 0.0);
        en_buf.assign(en.cap * energy_kinds.size(), 0.0);
        kin.time.assign(kin.cap, 0.0);
        kin_pos.assign(kin.cap * nb * 3, 0.0);
        kin_quat.assign(kin.cap * nb * 4, 0.0);
        kin_nodes.assign(kin.cap * n_nodes * 3, 0.0);
        kin_fields.assign(kin.cap * field_values, 0.0);

        // From here on the file is always consistent on disk: HDF5 orders its metadata
        // writes so that a reader (or a crash) sees a valid file at every moment.
        check(H5Fstart_swmr_write(file), "starting SWMR write mode");
        state = State::started;
    }

    void flush() {
        if (state == State::finished) return;
        if (state == State::setup) start();
        if (io_failed) throw RunError("run file '" + path + "': an earlier write failed; nothing more is written");
        if (th.pending + en.pending + kin.pending == 0) return;
        // Phase 1: the data, then H5Fflush. Phase 2: the time vectors, then H5Fflush.
        // A time vector is the commit mark of its rows: whenever it has n entries,
        // every dataset of its group holds n complete rows on disk.
        const std::size_t nb = body_names.size();
        if (th.pending > 0)
            for (const auto& o : outputs)
                append_columns(o.d, th.committed, th.pending, o.components.size(), th_buf.data(), th_cols, o.offset);
        if (en.pending > 0)
            for (std::size_t j = 0; j < en_d.size(); ++j)
                append_columns(en_d[j], en.committed, en.pending, 1, en_buf.data(), en_d.size(), j);
        if (kin.pending > 0) {
            append_rows(pos_d, kin.committed, kin.pending, nb, 3, 3, kin_pos.data());
            append_rows(quat_d, kin.committed, kin.pending, nb, 4, 3, kin_quat.data());
            append_rows(nodes_d, kin.committed, kin.pending, n_nodes, 3, 3, kin_nodes.data());
            for (const auto& fd : fields) append_field(fd, kin.committed, kin.pending);
        }
        check(H5Fflush(file, H5F_SCOPE_LOCAL), "flushing", path);
        for (Stream* s : {&th, &en, &kin})
            if (s->pending > 0) append_rows(s->time_d, s->committed, s->pending, 0, 0, 1, s->time.data());
        check(H5Fflush(file, H5F_SCOPE_LOCAL), "flushing", path);
        for (Stream* s : {&th, &en, &kin}) {
            s->committed += s->pending;
            s->pending = 0;
        }
    }

    void close_datasets() {
        auto close = [](Dset& d) {
            if (d.id >= 0) H5Dclose(d.id);
            d.id = -1;
        };
        for (auto& o : outputs) close(o.d);
        for (auto& d : en_d) close(d);
        for (Stream* s : {&th, &en, &kin}) close(s->time_d);
        close(pos_d);
        close(quat_d);
        close(nodes_d);
        for (auto& fd : fields) close(fd.d);
    }

    void finish(std::string status, std::string message, const RunStats& stats, bool rethrow) {
        if (state == State::finished) return;
        std::exception_ptr err;
        try {
            if (!io_failed) flush();  // starts the file if no sample came
        } catch (const std::exception& e) {
            err = std::current_exception();
            if (status == "completed") {
                status = "failed";
                message = std::string("writing the run file failed: ") + e.what();
            }
        }
        close_datasets();
        if (file >= 0 && H5Fclose(file) < 0 && !err) {
            try {
                io_error("closing");
            } catch (...) {
                err = std::current_exception();
            }
        }
        file = -1;
        state = State::finished;
        // SWMR writing forbids new objects and attribute changes: reopen the file
        // normally to set the final status and add the injury values.
        try {
            const Own fapl = file_access();
            file = check_id(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.id), "reopening to set the status");
            {
                const Own run(check_id(H5Gopen2(file, "/run", H5P_DEFAULT), "opening /run"));
                write_run_attributes(run.id, status, message, stats);
                const Own inj(check_id(H5Gopen2(file, "/injury", H5P_DEFAULT), "opening /injury"));
                for (const auto& i : injuries) {
                    const std::string where = "/injury/" + i.name;
                    const Own space(H5Screate(H5S_SCALAR));
                    const Own d(check_id(H5Dcreate2(inj.id, i.name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT,
                                                    H5P_DEFAULT, H5P_DEFAULT),
                                         "creating " + where));
                    check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &i.value),
                          "writing " + where);
                    attr(d.id, "unit", i.unit, where);
                    if (i.t1) attr(d.id, "t1", *i.t1, where);
                    if (i.t2) attr(d.id, "t2", *i.t2, where);
                }
            }
            const hid_t f = file;
            file = -1;
            if (H5Fclose(f) < 0) io_error("closing");
        } catch (...) {
            if (file >= 0) H5Fclose(file);
            file = -1;
            if (!err) err = std::current_exception();
        }
        if (!err && mesh && !mesh->node_ids.empty() && !mesh->blocks.empty()) {
            try {
                write_xdmf(path);
            } catch (...) {
                err = std::current_exception();
            }
        }
        if (err && rethrow) std::rethrow_exception(err);
    }

    void require_running(const char* what) {
        if (state == State::finished)
            throw std::logic_error(std::string("RunWriter::") + what + " after complete/fail (file '" + path + "')");
        if (state == State::setup) start();
    }
};

RunWriter::RunWriter(std::string path, RunInfo info) : impl_(std::make_unique<Impl>()) {
    Hdf5Lock lock;
    impl_->path = std::move(path);
    impl_->info = std::move(info);
    std::error_code ec;
    const std::string xdmf = xdmf_path_for(impl_->path);
    if (xdmf != impl_->path) std::filesystem::remove(xdmf, ec);  // a stale one would describe another run
    impl_->create();
}

RunWriter::~RunWriter() {
    if (!impl_) return;
    try {
        Hdf5Lock lock;
        impl_->finish("failed", "run did not finish", RunStats{}, false);
    } catch (...) {
    }
    try {
        Hdf5Lock lock;
        impl_->close_datasets();
        if (impl_->file >= 0) H5Fclose(impl_->file);
    } catch (...) {
    }
}

RunWriter::RunWriter(RunWriter&&) noexcept = default;

std::size_t RunWriter::add_time_history(std::string name, std::vector<std::string> components, std::string unit,
                                        std::string signal_type, std::string filter) {
    Impl& m = *impl_;
    m.require_setup("add_time_history");
    check_name(name, "time-history output");
    for (const auto& o : m.outputs)
        if (o.name == name) throw UserError("run file: two time-history outputs are named '" + name + "'");
    if (components.empty()) throw UserError("run file: time-history output '" + name + "' has no components");
    for (std::size_t i = 0; i < components.size(); ++i) {
        const auto& c = components[i];
        if (c.empty() || c.find_first_of(" \t\n/") != std::string::npos)
            throw UserError("run file: time-history output '" + name + "' has component '" + c +
                            "': component names must be non-empty without spaces or '/'");
        if (std::find(components.begin(), components.begin() + std::ptrdiff_t(i), c) !=
            components.begin() + std::ptrdiff_t(i))
            throw UserError("run file: time-history output '" + name + "' has component '" + c + "' twice");
    }
    const std::size_t offset = m.th_cols;
    m.th_cols += components.size();
    Output o;
    o.name = std::move(name);
    o.components = std::move(components);
    o.unit = std::move(unit);
    o.signal_type = std::move(signal_type);
    o.filter = std::move(filter);
    o.offset = offset;
    m.outputs.push_back(std::move(o));
    return offset;
}

void RunWriter::declare_energy(std::vector<std::string> extra_kinds) {
    Impl& m = *impl_;
    m.require_setup("declare_energy");
    for (auto& k : extra_kinds) {
        check_name(k, "energy kind");
        if (std::find(m.energy_kinds.begin(), m.energy_kinds.end(), k) != m.energy_kinds.end())
            throw UserError("run file: energy kind '" + k + "' is declared twice (or is a standard kind)");
        m.energy_kinds.push_back(std::move(k));
    }
}

void RunWriter::declare_kinematics(std::vector<std::string> body_names, std::size_t n_nodes) {
    Impl& m = *impl_;
    m.require_setup("declare_kinematics");
    m.body_names = std::move(body_names);
    m.n_nodes = n_nodes;
    m.kinematics_declared = true;
}

void RunWriter::set_mesh(Mesh mesh) {
    Impl& m = *impl_;
    m.require_setup("set_mesh");
    const std::size_t nn = mesh.node_ids.size(), np = mesh.part_names.size();
    for (const auto& b : mesh.blocks) {
        const std::size_t npe = nodes_per_element(b.type);
        const std::size_t ne = b.part.size();
        if (b.connectivity.size() != ne * npe)
            throw std::invalid_argument("RunWriter::set_mesh: a " + b.type + " block has " + std::to_string(ne) +
                                        " elements (part) but " + std::to_string(b.connectivity.size()) +
                                        " connectivity entries");
        if (!b.element_ids.empty() && b.element_ids.size() != ne)
            throw std::invalid_argument("RunWriter::set_mesh: a " + b.type + " block has " + std::to_string(ne) +
                                        " elements but " + std::to_string(b.element_ids.size()) + " element ids");
        for (const auto n : b.connectivity)
            if (n < 0 || std::size_t(n) >= nn)
                throw std::invalid_argument("RunWriter::set_mesh: node row " + std::to_string(n) + " in a " + b.type +
                                            " block is outside 0.." + std::to_string(nn) + "-1");
        for (const auto p : b.part)
            if (p < 0 || std::size_t(p) >= np)
                throw std::invalid_argument("RunWriter::set_mesh: part index " + std::to_string(p) +
                                            " outside the " + std::to_string(np) + " part names");
    }
    m.mesh = std::move(mesh);
}

std::size_t RunWriter::add_kinematics_field(std::string path, std::size_t rows, std::size_t components,
                                            std::string unit,
                                            std::vector<std::pair<std::string, std::string>> attributes) {
    Impl& m = *impl_;
    m.require_setup("add_kinematics_field");
    if (path.size() < 2 || path[0] != '/' || path.back() == '/' || path.find("//") != std::string::npos)
        throw std::invalid_argument("RunWriter::add_kinematics_field: '" + path + "' is not an absolute dataset path");
    for (const char* reserved : {"/run", "/time_history", "/energy", "/kinematics", "/mesh", "/injury"}) {
        const std::string r = reserved;
        if (path == r || path.rfind(r + "/", 0) == 0)
            throw std::invalid_argument("RunWriter::add_kinematics_field: '" + path + "' is inside " + r);
    }
    for (const auto& f : m.fields)
        if (f.path == path || f.path.rfind(path + "/", 0) == 0 || path.rfind(f.path + "/", 0) == 0)
            throw UserError("run file: the field '" + path + "' collides with '" + f.path + "'");
    if (rows == 0) throw std::invalid_argument("RunWriter::add_kinematics_field: '" + path + "' has no rows");
    Field f;
    f.path = std::move(path);
    f.rows = rows;
    f.components = components;
    f.unit = std::move(unit);
    f.attributes = std::move(attributes);
    f.offset = m.field_values;
    m.field_values += f.values();
    m.fields.push_back(std::move(f));
    return m.fields.back().offset;
}

void RunWriter::set_group_attribute(std::string group, std::string name, std::string value) {
    Impl& m = *impl_;
    m.require_setup("set_group_attribute");
    bool known = false;
    for (const auto& f : m.fields) known = known || f.path.rfind(group + "/", 0) == 0;
    if (!known)
        throw std::invalid_argument("RunWriter::set_group_attribute: '" + group +
                                    "' is not a group of a declared kinematics field");
    m.group_attributes.push_back({std::move(group), std::move(name), std::move(value)});
}

void RunWriter::set_expected_samples(std::size_t n) {
    impl_->flush_every = n == 0 ? 0 : std::max<std::size_t>(1, (n + 99) / 100);
}

void RunWriter::start() {
    Hdf5Lock lock;
    impl_->require_running("start");
}

void RunWriter::append_time_history_sample(double t, std::span<const double> row) {
    Impl& m = *impl_;
    if (m.state != Impl::State::started) {
        Hdf5Lock lock;
        m.require_running("append_time_history_sample");
    }
    if (row.size() != m.th_cols)
        throw std::invalid_argument("RunWriter::append_time_history_sample: " + std::to_string(row.size()) +
                                    " values for " + std::to_string(m.th_cols) + " columns");
    if (m.th_cols > 0) std::memcpy(m.th_buf.data() + m.th.pending * m.th_cols, row.data(), m.th_cols * sizeof(double));
    m.th.time[m.th.pending++] = t;
    if (m.th.pending == m.th.cap || (m.flush_every > 0 && m.th.pending >= m.flush_every)) flush();
}

void RunWriter::append_energy(double t, std::span<const double> values) {
    Impl& m = *impl_;
    if (m.state != Impl::State::started) {
        Hdf5Lock lock;
        m.require_running("append_energy");
    }
    const std::size_t k = m.energy_kinds.size();
    if (values.size() != k)
        throw std::invalid_argument("RunWriter::append_energy: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(k) + " energy kinds");
    std::memcpy(m.en_buf.data() + m.en.pending * k, values.data(), k * sizeof(double));
    m.en.time[m.en.pending++] = t;
    if (m.en.pending == m.en.cap) flush();
}

void RunWriter::append_kinematics(double t, std::span<const double> body_positions,
                                  std::span<const double> body_quaternions, std::span<const double> node_coordinates,
                                  std::span<const double> fields) {
    Impl& m = *impl_;
    if (m.state != Impl::State::started) {
        Hdf5Lock lock;
        m.require_running("append_kinematics");
    }
    const std::size_t nb = m.body_names.size(), nn = m.n_nodes;
    if (body_positions.size() != nb * 3 || body_quaternions.size() != nb * 4 || node_coordinates.size() != nn * 3)
        throw std::invalid_argument("RunWriter::append_kinematics: expected " + std::to_string(nb * 3) + ", " +
                                    std::to_string(nb * 4) + " and " + std::to_string(nn * 3) + " values, got " +
                                    std::to_string(body_positions.size()) + ", " +
                                    std::to_string(body_quaternions.size()) + " and " +
                                    std::to_string(node_coordinates.size()));
    if (fields.size() != m.field_values)
        throw std::invalid_argument("RunWriter::append_kinematics: " + std::to_string(fields.size()) +
                                    " field values for " + std::to_string(m.field_values));
    const std::size_t i = m.kin.pending;
    if (m.field_values > 0)
        std::memcpy(m.kin_fields.data() + i * m.field_values, fields.data(), m.field_values * sizeof(double));
    if (nb > 0) {
        std::memcpy(m.kin_pos.data() + i * nb * 3, body_positions.data(), nb * 3 * sizeof(double));
        std::memcpy(m.kin_quat.data() + i * nb * 4, body_quaternions.data(), nb * 4 * sizeof(double));
    }
    if (nn > 0) std::memcpy(m.kin_nodes.data() + i * nn * 3, node_coordinates.data(), nn * 3 * sizeof(double));
    m.kin.time[m.kin.pending++] = t;
    if (m.kin.pending == m.kin.cap) flush();
}

void RunWriter::flush() {
    Hdf5Lock lock;
    impl_->flush();
}

void RunWriter::write_injury(std::string name, double value, std::string unit, std::optional<double> t1,
                             std::optional<double> t2) {
    Impl& m = *impl_;
    if (m.state == Impl::State::finished)
        throw std::logic_error("RunWriter::write_injury after complete/fail (file '" + m.path + "')");
    check_name(name, "injury criterion");
    for (auto& i : m.injuries)
        if (i.name == name) {
            i = PendingInjury{std::move(name), value, std::move(unit), t1, t2};
            return;
        }
    m.injuries.push_back(PendingInjury{std::move(name), value, std::move(unit), t1, t2});
}

void RunWriter::complete(const RunStats& stats) {
    Hdf5Lock lock;
    if (impl_->state == Impl::State::finished)
        throw std::logic_error("RunWriter::complete after complete/fail (file '" + impl_->path + "')");
    impl_->finish("completed", "", stats, true);
}

void RunWriter::fail(std::string_view message, const RunStats& stats) {
    Hdf5Lock lock;
    impl_->finish("failed", std::string(message), stats, true);
}

const std::string& RunWriter::path() const { return impl_->path; }
std::size_t RunWriter::time_history_columns() const { return impl_->th_cols; }
std::size_t RunWriter::kinematics_field_values() const { return impl_->field_values; }
const std::vector<std::string>& RunWriter::energy_kinds() const { return impl_->energy_kinds; }
std::size_t RunWriter::flushed_samples() const { return impl_->th.committed; }
bool RunWriter::finished() const { return impl_->state == Impl::State::finished; }

}  // namespace occ::output
