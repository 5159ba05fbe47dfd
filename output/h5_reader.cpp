#include "output/h5_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <sstream>

#include "common/error.hpp"

namespace occ::output {

// ---------------------------------------------------------------------------------
// detail: lock, error stack, closest names
namespace detail {
namespace {
std::recursive_mutex& hdf5_mutex() {
    static std::recursive_mutex m;
    return m;
}
herr_t walk_cb(unsigned, const H5E_error2_t* e, void* data) {
    auto* parts = static_cast<std::vector<std::string>*>(data);
    if (e->desc && *e->desc) {
        std::string d = e->desc;
        if (std::find(parts->begin(), parts->end(), d) == parts->end()) parts->push_back(std::move(d));
    }
    return 0;
}
}  // namespace

Hdf5Lock::Hdf5Lock() {
    hdf5_mutex().lock();
    // Per thread in thread-safe HDF5 builds, global otherwise: set it every time.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
Hdf5Lock::~Hdf5Lock() { hdf5_mutex().unlock(); }

std::string hdf5_error() {
    std::vector<std::string> parts;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk_cb, &parts);
    H5Eclear2(H5E_DEFAULT);
    if (parts.empty()) return "HDF5 error";
    // The most specific description says what happened (often with errno's text);
    // the outermost one says which operation failed.
    std::string s = parts.front();
    if (parts.size() > 1) s += " (" + parts.back() + ")";
    return s;
}

std::string closest_names(std::string_view name, const std::vector<std::string>& names, std::size_t count) {
    auto lower = [](std::string_view s) {
        std::string r(s);
        for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
        return r;
    };
    const std::string a = lower(name);
    auto distance = [&](const std::string& b) {
        std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
        std::iota(prev.begin(), prev.end(), std::size_t{0});
        for (std::size_t i = 1; i <= a.size(); ++i) {
            cur[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
                cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            std::swap(prev, cur);
        }
        return prev[b.size()];
    };
    std::vector<std::pair<std::size_t, std::string>> scored;
    for (const auto& n : names) scored.emplace_back(distance(lower(n)), n);
    std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::string out;
    for (std::size_t i = 0; i < scored.size() && i < count; ++i) {
        if (!out.empty()) out += ", ";
        out += "'" + scored[i].second + "'";
    }
    return out;
}
}  // namespace detail

namespace {

using detail::Hdf5Lock;
using detail::hdf5_error;

// RAII for an HDF5 identifier.
class Id {
public:
    Id() = default;
    explicit Id(hid_t id) : id_(id) {}
    ~Id() { reset(); }
    Id(Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
    Id& operator=(Id&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = o.id_;
            o.id_ = -1;
        }
        return *this;
    }
    Id(const Id&) = delete;
    Id& operator=(const Id&) = delete;
    hid_t get() const { return id_; }
    explicit operator bool() const { return id_ >= 0; }
    void reset() {
        if (id_ >= 0) H5Idec_ref(id_);
        id_ = -1;
    }

private:
    hid_t id_ = -1;
};

std::string str(std::string_view s) { return std::string(s); }

}  // namespace

struct RunFile::Impl {
    std::string path;
    Id file;
    bool swmr = false;
    RunAttributes run;
    std::vector<TimeHistoryInfo> outputs;

    [[noreturn]] void fail(const std::string& what) const {
        throw UserError("run file '" + path + "': " + what);
    }

    Id open_dataset(std::string_view name) const {
        const std::string n = str(name);
        if (!object_exists(n)) fail("has no dataset '" + n + "'");
        Id d(H5Dopen2(file.get(), n.c_str(), H5P_DEFAULT));
        if (!d) fail("cannot open dataset '" + n + "': " + hdf5_error());
        if (swmr) H5Drefresh(d.get());  // see the writer's latest flush
        return d;
    }

    // H5Lexists fails on "a/b" when "a" is missing: walk the path.
    bool object_exists(const std::string& p) const {
        std::string sofar;
        std::size_t pos = 0;
        while (pos < p.size()) {
            std::size_t next = p.find('/', pos);
            if (next == std::string::npos) next = p.size();
            const std::string part = p.substr(pos, next - pos);
            pos = next + 1;
            if (part.empty()) {
                if (sofar.empty()) sofar = "/";
                continue;
            }
            sofar += (sofar.empty() || sofar.back() == '/') ? part : "/" + part;
            const htri_t e = H5Lexists(file.get(), sofar.c_str(), H5P_DEFAULT);
            if (e <= 0) {
                H5Eclear2(H5E_DEFAULT);
                return false;
            }
            if (H5Oexists_by_name(file.get(), sofar.c_str(), H5P_DEFAULT) <= 0) {
                H5Eclear2(H5E_DEFAULT);
                return false;
            }
        }
        return true;
    }

    std::vector<std::size_t> dims(hid_t d, const std::string& name) const {
        Id s(H5Dget_space(d));
        if (!s) fail("cannot read the shape of '" + name + "': " + hdf5_error());
        const int rank = H5Sget_simple_extent_ndims(s.get());
        if (rank < 0) fail("cannot read the shape of '" + name + "': " + hdf5_error());
        std::vector<hsize_t> h(std::size_t(rank) + 1);
        H5Sget_simple_extent_dims(s.get(), h.data(), nullptr);
        return std::vector<std::size_t>(h.begin(), h.begin() + rank);
    }

    // The children of a group in creation order (name order where not tracked), with
    // whether each is a dataset.
    std::vector<std::pair<std::string, bool>> children(const std::string& group) const {
        std::vector<std::pair<std::string, bool>> out;
        if (!object_exists(group)) fail("has no group '" + group + "'");
        Id g(H5Gopen2(file.get(), group.c_str(), H5P_DEFAULT));
        if (!g) fail("cannot open group '" + group + "': " + hdf5_error());
        struct Ctx {
            std::vector<std::string> names;
        } ctx;
        auto cb = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
            static_cast<Ctx*>(data)->names.emplace_back(name);
            return 0;
        };
        hsize_t idx = 0;
        if (H5Literate(g.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, cb, &ctx) < 0) {
            H5Eclear2(H5E_DEFAULT);
            ctx.names.clear();
            idx = 0;
            if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, cb, &ctx) < 0)
                fail("cannot list group '" + group + "': " + hdf5_error());
        }
        for (auto& n : ctx.names) {
            Id o(H5Oopen(g.get(), n.c_str(), H5P_DEFAULT));
            const bool is_dataset = o && H5Iget_type(o.get()) == H5I_DATASET;
            H5Eclear2(H5E_DEFAULT);
            out.emplace_back(std::move(n), is_dataset);
        }
        return out;
    }

    bool has_attribute(hid_t obj, const char* name) const {
        const htri_t e = H5Aexists(obj, name);
        if (e < 0) H5Eclear2(H5E_DEFAULT);
        return e > 0;
    }

    std::string string_attribute(hid_t obj, const char* name, const std::string& where) const {
        if (!has_attribute(obj, name)) fail("'" + where + "' has no attribute '" + name + "'");
        Id a(H5Aopen(obj, name, H5P_DEFAULT));
        Id t(H5Aget_type(a.get()));
        if (!a || !t || H5Tget_class(t.get()) != H5T_STRING)
            fail("attribute '" + std::string(name) + "' of '" + where + "' is not a string");
        if (H5Tis_variable_str(t.get()) > 0) {
            Id mt(H5Tcopy(H5T_C_S1));
            H5Tset_size(mt.get(), H5T_VARIABLE);
            H5Tset_cset(mt.get(), H5Tget_cset(t.get()));
            char* s = nullptr;
            if (H5Aread(a.get(), mt.get(), &s) < 0)
                fail("cannot read attribute '" + std::string(name) + "' of '" + where + "': " + hdf5_error());
            std::string r = s ? s : "";
            H5free_memory(s);
            return r;
        }
        const std::size_t n = H5Tget_size(t.get());
        std::string r(n, '\0');
        Id mt(H5Tcopy(t.get()));
        if (H5Aread(a.get(), mt.get(), r.data()) < 0)
            fail("cannot read attribute '" + std::string(name) + "' of '" + where + "': " + hdf5_error());
        r.resize(std::strlen(r.c_str()));
        return r;
    }

    template <class T>
    T number_attribute(hid_t obj, const char* name, const std::string& where, hid_t mem_type) const {
        if (!has_attribute(obj, name)) fail("'" + where + "' has no attribute '" + name + "'");
        Id a(H5Aopen(obj, name, H5P_DEFAULT));
        T v{};
        if (!a || H5Aread(a.get(), mem_type, &v) < 0)
            fail("cannot read attribute '" + std::string(name) + "' of '" + where + "' as a number: " + hdf5_error());
        return v;
    }

    std::vector<double> read_column(const std::string& name, std::size_t col, std::size_t rows) const {
        Id d = open_dataset(name);
        const auto sh = dims(d.get(), name);
        if (sh.size() != 2) fail("'" + name + "' is not a 2-d dataset");
        if (sh[0] < rows)
            fail("'" + name + "' has " + std::to_string(sh[0]) + " rows but its time vector has " +
                 std::to_string(rows) + " (damaged file)");
        std::vector<double> out(rows);
        if (rows == 0) return out;
        Id fs(H5Dget_space(d.get()));
        const hsize_t start[2] = {0, hsize_t(col)}, count[2] = {hsize_t(rows), 1};
        const hsize_t mdims[1] = {hsize_t(rows)};
        Id ms(H5Screate_simple(1, mdims, nullptr));
        if (H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
            H5Dread(d.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, out.data()) < 0)
            fail("cannot read '" + name + "': " + hdf5_error());
        return out;
    }

    // The first `rows` entries of a 1-d dataset (all of them when rows is npos).
    std::vector<double> read_vector(const std::string& name, std::size_t rows = std::size_t(-1)) const {
        Id d = open_dataset(name);
        const auto sh = dims(d.get(), name);
        if (sh.size() != 1) fail("'" + name + "' is not a 1-d dataset");
        if (rows == std::size_t(-1)) rows = sh[0];
        if (sh[0] < rows)
            fail("'" + name + "' has " + std::to_string(sh[0]) + " entries but its time vector has " +
                 std::to_string(rows) + " (damaged file)");
        std::vector<double> out(rows);
        if (rows == 0) return out;
        Id fs(H5Dget_space(d.get()));
        const hsize_t start[1] = {0}, count[1] = {hsize_t(rows)};
        Id ms(H5Screate_simple(1, count, nullptr));
        if (H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
            H5Dread(d.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, out.data()) < 0)
            fail("cannot read '" + name + "': " + hdf5_error());
        return out;
    }

    template <class T>
    std::vector<T> read_all(std::string_view dataset, hid_t mem_type) const {
        const std::string name = str(dataset);
        Id d = open_dataset(name);
        const auto sh = dims(d.get(), name);
        const std::size_t n = std::accumulate(sh.begin(), sh.end(), std::size_t{1}, std::multiplies<>());
        std::vector<T> out(n);
        if (n > 0 && H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
            fail("cannot read '" + name + "': " + hdf5_error());
        return out;
    }

    std::size_t length(const std::string& name) const {
        Id d = open_dataset(name);
        const auto sh = dims(d.get(), name);
        if (sh.empty()) fail("'" + name + "' is a scalar, not a vector");
        return sh[0];
    }

    const TimeHistoryInfo& find_output(std::string_view name) const {
        for (const auto& o : outputs)
            if (o.name == name) return o;
        std::vector<std::string> names;
        for (const auto& o : outputs) names.push_back(o.name);
        if (names.empty()) fail("has no time-history output '" + str(name) + "' (it has no time histories at all)");
        fail("has no time-history output '" + str(name) + "'; closest: " + detail::closest_names(name, names) +
             " (" + std::to_string(names.size()) + " outputs in the file)");
    }

    std::size_t find_component(const TimeHistoryInfo& o, std::string_view component) const {
        for (std::size_t i = 0; i < o.components.size(); ++i)
            if (o.components[i] == component) return i;
        std::string all;
        for (const auto& c : o.components) all += (all.empty() ? "" : " ") + c;
        fail("time-history output '" + o.name + "' has no component '" + str(component) + "' (it has: " + all + ")");
    }
};

RunFile::RunFile(const std::string& path) : impl_(std::make_unique<Impl>()) {
    Hdf5Lock lock;
    Impl& m = *impl_;
    m.path = path;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw UserError("cannot open run file '" + path + "': no such file");
    if (std::filesystem::is_directory(path, ec))
        throw UserError("cannot open run file '" + path + "': it is a directory");
    Id fapl(H5Pcreate(H5P_FILE_ACCESS));
    H5Pset_file_locking(fapl.get(), true, true);
    // A SWMR reader retries a metadata block whose checksum fails, with exponential back-off
    // for up to an hour by default (HDF5's 100 attempts): waiting for a writer that may be
    // dead. 16 attempts wait at most a few tens of milliseconds, then the open or read fails
    // with HDF5's message. Seen: a test parent asleep for minutes on a file killed mid-flush.
    H5Pset_metadata_read_attempts(fapl.get(), 16);
    m.file = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()));
    if (!m.file) {
        const std::string first = hdf5_error();
        // A writer still has it (running, or killed): SWMR readers may open it anyway.
        m.file = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.get()));
        if (!m.file) {
            H5Eclear2(H5E_DEFAULT);
            throw UserError("cannot open run file '" + path + "': " + first);
        }
        m.swmr = true;
    }
    if (!m.object_exists("/run")) m.fail("is not an occusim run file: it has no group /run");
    Id run(H5Oopen(m.file.get(), "/run", H5P_DEFAULT));
    RunAttributes& r = m.run;
    r.version = m.string_attribute(run.get(), "version", "/run");
    r.deck = m.string_attribute(run.get(), "deck", "/run");
    r.deck_sha256 = m.string_attribute(run.get(), "deck_sha256", "/run");
    r.status = m.string_attribute(run.get(), "status", "/run");
    r.message = m.string_attribute(run.get(), "message", "/run");
    r.wall_seconds = m.number_attribute<double>(run.get(), "wall_seconds", "/run", H5T_NATIVE_DOUBLE);
    r.steps = m.number_attribute<std::int64_t>(run.get(), "steps", "/run", H5T_NATIVE_INT64);
    r.dt_min = m.number_attribute<double>(run.get(), "dt_min", "/run", H5T_NATIVE_DOUBLE);
    r.dt_max = m.number_attribute<double>(run.get(), "dt_max", "/run", H5T_NATIVE_DOUBLE);

    for (const auto& [name, is_dataset] : m.children("/time_history")) {
        if (name == "time" || !is_dataset) continue;
        const std::string where = "/time_history/" + name;
        Id d = m.open_dataset(where);
        if (m.dims(d.get(), where).size() != 2) m.fail("'" + where + "' is not a 2-d dataset [n, components]");
        TimeHistoryInfo info;
        info.name = name;
        std::istringstream comps(m.string_attribute(d.get(), "components", where));
        for (std::string c; comps >> c;) info.components.push_back(c);
        info.unit = m.string_attribute(d.get(), "unit", where);
        info.signal_type = m.string_attribute(d.get(), "signal_type", where);
        info.filter = m.string_attribute(d.get(), "filter", where);
        m.outputs.push_back(std::move(info));
    }
}

RunFile::~RunFile() {
    if (impl_) {
        Hdf5Lock lock;
        impl_.reset();
    }
}
RunFile::RunFile(RunFile&&) noexcept = default;
RunFile& RunFile::operator=(RunFile&& o) noexcept {
    if (this != &o) {
        Hdf5Lock lock;
        impl_ = std::move(o.impl_);
    }
    return *this;
}

const std::string& RunFile::path() const { return impl_->path; }
bool RunFile::opened_swmr() const { return impl_->swmr; }
const RunAttributes& RunFile::run() const { return impl_->run; }
const std::vector<TimeHistoryInfo>& RunFile::time_histories() const { return impl_->outputs; }
const TimeHistoryInfo& RunFile::time_history(std::string_view name) const { return impl_->find_output(name); }

std::size_t RunFile::samples() const {
    Hdf5Lock lock;
    return impl_->length("/time_history/time");
}

std::vector<double> RunFile::time() const {
    Hdf5Lock lock;
    return impl_->read_vector("/time_history/time");
}

std::vector<double> RunFile::component(std::string_view output, std::string_view comp) const {
    const auto& o = impl_->find_output(output);
    return component(output, impl_->find_component(o, comp));
}

std::vector<double> RunFile::component(std::string_view output, std::size_t index) const {
    Hdf5Lock lock;
    const auto& o = impl_->find_output(output);
    if (index >= o.components.size())
        impl_->fail("time-history output '" + o.name + "' has " + std::to_string(o.components.size()) +
                    " components, not " + std::to_string(index + 1));
    const std::size_t n = impl_->length("/time_history/time");
    return impl_->read_column("/time_history/" + o.name, index, n);
}

Series RunFile::series(std::string_view output, std::string_view comp) const {
    Hdf5Lock lock;
    const auto& o = impl_->find_output(output);
    const std::size_t index = impl_->find_component(o, comp);
    Series s;
    s.time = impl_->read_vector("/time_history/time");  // first: data rows are >= time rows
    s.values = impl_->read_column("/time_history/" + o.name, index, s.time.size());
    return s;
}

std::vector<Injury> RunFile::injuries() const {
    Hdf5Lock lock;
    std::vector<Injury> out;
    for (const auto& [name, is_dataset] : impl_->children("/injury")) {
        if (!is_dataset) continue;
        const std::string where = "/injury/" + name;
        Id d = impl_->open_dataset(where);
        if (!impl_->dims(d.get(), where).empty()) impl_->fail("'" + where + "' is not a scalar dataset");
        Injury inj;
        inj.name = name;
        if (H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &inj.value) < 0)
            impl_->fail("cannot read '" + where + "': " + hdf5_error());
        inj.unit = impl_->string_attribute(d.get(), "unit", where);
        if (impl_->has_attribute(d.get(), "t1"))
            inj.t1 = impl_->number_attribute<double>(d.get(), "t1", where, H5T_NATIVE_DOUBLE);
        if (impl_->has_attribute(d.get(), "t2"))
            inj.t2 = impl_->number_attribute<double>(d.get(), "t2", where, H5T_NATIVE_DOUBLE);
        out.push_back(std::move(inj));
    }
    return out;
}

std::vector<std::string> RunFile::energy_kinds() const {
    Hdf5Lock lock;
    std::vector<std::string> out;
    for (const auto& [name, is_dataset] : impl_->children("/energy"))
        if (is_dataset && name != "time") out.push_back(name);
    return out;
}

std::vector<double> RunFile::energy_time() const {
    Hdf5Lock lock;
    return impl_->read_vector("/energy/time");
}

std::vector<double> RunFile::energy(std::string_view kind) const {
    const auto kinds = energy_kinds();
    Hdf5Lock lock;
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
        impl_->fail("has no energy '" + str(kind) + "'; closest: " + detail::closest_names(kind, kinds));
    const std::size_t n = impl_->length("/energy/time");
    return impl_->read_vector("/energy/" + str(kind), n);
}

std::vector<double> RunFile::kinematics_time() const {
    Hdf5Lock lock;
    return impl_->read_vector("/kinematics/time");
}

std::vector<std::string> RunFile::body_names() const { return read_strings("/kinematics/body_names"); }
std::vector<std::string> RunFile::part_names() const { return read_strings("/mesh/part_names"); }

std::size_t RunFile::n_nodes() const {
    Hdf5Lock lock;
    return impl_->length("/mesh/node_ids");
}

std::vector<MeshBlockInfo> RunFile::mesh_blocks() const {
    Hdf5Lock lock;
    std::vector<MeshBlockInfo> out;
    for (const auto& [name, is_dataset] : impl_->children("/mesh")) {
        if (is_dataset) continue;
        const std::string where = "/mesh/" + name + "/connectivity";
        if (!impl_->object_exists(where)) continue;
        Id d = impl_->open_dataset(where);
        const auto sh = impl_->dims(d.get(), where);
        if (sh.size() != 2) impl_->fail("'" + where + "' is not a 2-d dataset [elements, nodes per element]");
        out.push_back({name, sh[0], sh[1]});
    }
    return out;
}

std::vector<std::size_t> RunFile::shape(std::string_view dataset) const {
    Hdf5Lock lock;
    Id d = impl_->open_dataset(dataset);
    return impl_->dims(d.get(), str(dataset));
}

std::vector<double> RunFile::read_doubles(std::string_view dataset) const {
    Hdf5Lock lock;
    return impl_->read_all<double>(dataset, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> RunFile::read_ints(std::string_view dataset) const {
    Hdf5Lock lock;
    return impl_->read_all<std::int64_t>(dataset, H5T_NATIVE_INT64);
}

std::vector<std::string> RunFile::read_strings(std::string_view dataset) const {
    Hdf5Lock lock;
    const std::string name = str(dataset);
    Id d = impl_->open_dataset(name);
    const auto sh = impl_->dims(d.get(), name);
    const std::size_t n = std::accumulate(sh.begin(), sh.end(), std::size_t{1}, std::multiplies<>());
    std::vector<std::string> out;
    if (n == 0) return out;
    Id t(H5Dget_type(d.get()));
    if (H5Tget_class(t.get()) != H5T_STRING) impl_->fail("'" + name + "' is not a string dataset");
    if (H5Tis_variable_str(t.get()) > 0) {
        Id mt(H5Tcopy(H5T_C_S1));
        H5Tset_size(mt.get(), H5T_VARIABLE);
        H5Tset_cset(mt.get(), H5Tget_cset(t.get()));
        std::vector<char*> p(n, nullptr);
        if (H5Dread(d.get(), mt.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0)
            impl_->fail("cannot read '" + name + "': " + hdf5_error());
        for (char* s : p) {
            out.emplace_back(s ? s : "");
            H5free_memory(s);
        }
    } else {
        const std::size_t len = H5Tget_size(t.get());
        std::string buf(n * len, '\0');
        if (H5Dread(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
            impl_->fail("cannot read '" + name + "': " + hdf5_error());
        for (std::size_t i = 0; i < n; ++i) {
            std::string s = buf.substr(i * len, len);
            s.resize(std::strlen(s.c_str()));
            out.push_back(std::move(s));
        }
    }
    return out;
}

bool RunFile::exists(std::string_view object) const {
    Hdf5Lock lock;
    return impl_->object_exists(str(object));
}

std::vector<RunFile::Member> RunFile::members(std::string_view group) const {
    Hdf5Lock lock;
    std::vector<Member> out;
    for (auto& [name, is_dataset] : impl_->children(str(group))) out.push_back({std::move(name), is_dataset});
    return out;
}

void recover_run_file(const std::string& path) {
    Hdf5Lock lock;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw UserError("cannot recover run file '" + path + "': no such file");
    Id fapl(H5Pcreate(H5P_FILE_ACCESS));
    // The property h5clear sets: open a file whose writer died, clearing its flags.
    hbool_t clear = true;
    if (H5Pset(fapl.get(), "clear_status_flags", &clear) < 0)
        throw UserError("cannot recover run file '" + path + "': this HDF5 library cannot clear file flags (" +
                        hdf5_error() + ")");
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
    if (f < 0 || H5Fclose(f) < 0) throw UserError("cannot recover run file '" + path + "': " + hdf5_error());
}

}  // namespace occ::output
