// The HDF5 run file: writer -> reader round trip, flushing, crash consistency
// (SIGKILL), failure marking, errors; SHA-256; XDMF.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/error.hpp"
#include "output/h5_reader.hpp"
#include "output/h5_writer.hpp"
#include "output/sha256.hpp"
#include "output/xdmf.hpp"

namespace fs = std::filesystem;
using namespace occ::output;

namespace {

// A forked child must never hang the suite: wait at most `seconds` for it, then kill it
// and report what it was doing (once, in a fresh clone, this test sat at zero CPU).
std::string child_state(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat"), wchan("/proc/" + std::to_string(pid) + "/wchan");
    std::string s, w;
    std::getline(stat, s);
    std::getline(wchan, w);
    return "child " + std::to_string(pid) + " stat: " + s + " wchan: " + w;
}

// Returns true and the status when the child ended in time.
bool wait_child(pid_t pid, int& status, int seconds) {
    for (int i = 0; i < seconds * 100; ++i) {
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid) return true;
        if (r < 0) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "timed out waiting for the child: " << child_state(pid);
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return false;
}

// Reads one byte from the child, or fails after `seconds`.
bool read_byte(int fd, pid_t pid, int seconds) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, seconds * 1000) != 1) {
        ADD_FAILURE() << "the child did not report within " << seconds << " s: " << child_state(pid);
        return false;
    }
    char c = 0;
    return read(fd, &c, 1) == 1;
}

const std::string python = "/usr/bin/python3";
const std::string check_script = std::string(OCC_TEST_DATA) + "/output/check_h5_layout.py";

// A fresh directory per test, removed when the test passed (kept to look at otherwise).
struct TestDir {
    fs::path path;
    TestDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = fs::temp_directory_path() / ("occ_h5_" + std::string(info->test_suite_name()) + "_" + info->name() +
                                            "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TestDir() {
        std::error_code ec;
        if (!::testing::Test::HasFailure()) fs::remove_all(path, ec);
    }
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Exit status of a shell command (-1 when it did not exit normally).
int run(const std::string& cmd) {
    const int r = std::system(cmd.c_str());
    return WIFEXITED(r) ? WEXITSTATUS(r) : -1;
}

int check_layout(const std::string& file, const std::string& args = "") {
    // Bounded (coreutils timeout): a reader stuck on a killed writer's file fails the test
    // with exit 124 instead of hanging the suite.
    return run("timeout 120 " + python + " " + quote(check_script) + " " + quote(file) + " " + args);
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The deterministic values every writer in these tests writes: exact in binary, so
// reader, h5py and writer agree to the last bit.
double t_of(std::size_t i) { return double(i) * 1e-4; }
double th_value(std::size_t i, std::size_t col) { return double(i) + 0.125 * double(col); }
double energy_value(std::size_t i, std::size_t kind) { return 10.0 * double(kind) + 0.5 * double(i); }
double node_value(std::size_t frame, std::size_t node, std::size_t c) {
    return double(frame) + 0.25 * double(node) + 0.0625 * double(c);
}

// A small model: a two-component and a four-component output, an extra energy
// kind, two bodies, 12 nodes, a hex8 block (2 elements) and a quad4 block (2 elements).
struct Model {
    Mesh mesh;
    std::vector<std::string> bodies{"pelvis", "thorax"};
    std::size_t n_nodes = 12;
    Model() {
        for (std::size_t i = 0; i < n_nodes; ++i) mesh.node_ids.push_back(std::int64_t(1000 + i));
        mesh.part_names = {"rib_foam", "skin"};
        ElementBlock hex{"hex8", {0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7, 8, 9, 10, 11}, {0, 0}, {1, 2}};
        ElementBlock quad{"quad4", {0, 1, 2, 3, 8, 9, 10, 11}, {1, 1}, {11, 12}};
        mesh.blocks = {hex, quad};
    }
    void declare(RunWriter& w) const {
        EXPECT_EQ(w.add_time_history("HEAD_ACC", {"X", "Y", "Z", "RES"}, "m/s^2", "acceleration", "CFC1000"), 0u);
        EXPECT_EQ(w.add_time_history("RIB_DEFL", {"D"}, "m", "displacement", "CFC180"), 4u);
        w.declare_energy({"friction"});
        w.declare_kinematics(bodies, n_nodes);
        w.set_mesh(mesh);
    }
};

// Appends sample i of every stream (kinematics every 10th sample).
struct Sampler {
    std::vector<double> row, energy, pos, quat, nodes;
    explicit Sampler(const RunWriter& w, const Model& m)
        : row(w.time_history_columns()), energy(w.energy_kinds().size()), pos(m.bodies.size() * 3),
          quat(m.bodies.size() * 4), nodes(m.n_nodes * 3) {}
    void append(RunWriter& w, std::size_t i) {
        for (std::size_t c = 0; c < row.size(); ++c) row[c] = th_value(i, c);
        w.append_time_history_sample(t_of(i), row);
        for (std::size_t k = 0; k < energy.size(); ++k) energy[k] = energy_value(i, k);
        w.append_energy(t_of(i), energy);
        if (i % 10 == 0) {
            const std::size_t frame = i / 10;
            for (std::size_t b = 0; b < pos.size() / 3; ++b) {
                for (std::size_t c = 0; c < 3; ++c) pos[3 * b + c] = double(frame) + double(b) + 0.5 * double(c);
                const double a = 0.1 * double(frame + b);
                quat[4 * b + 0] = std::cos(a);
                quat[4 * b + 1] = 0;
                quat[4 * b + 2] = 0;
                quat[4 * b + 3] = std::sin(a);
            }
            for (std::size_t n = 0; n < nodes.size() / 3; ++n)
                for (std::size_t c = 0; c < 3; ++c) nodes[3 * n + c] = node_value(frame, n, c);
            for (std::size_t k = 0; k < fields.size(); ++k) fields[k] = double(frame) * 100 + double(k);
            w.append_kinematics(t_of(i), pos, quat, nodes, fields);
        }
    }
    std::vector<double> fields;   // kinematics fields, when the test declares some
};

// Checks what a reader sees of samples [0, n): exact values in every stream.
void expect_samples(const RunFile& f, std::size_t n) {
    const auto t = f.time();
    ASSERT_EQ(t.size(), n);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(t[i], t_of(i)) << i;
    const auto res = f.series("HEAD_ACC", "RES");
    ASSERT_EQ(res.time, t);
    ASSERT_EQ(res.values.size(), n);
    const auto d = f.component("RIB_DEFL", "D");
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(res.values[i], th_value(i, 3)) << i;
        ASSERT_EQ(f.component("HEAD_ACC", std::size_t(0))[i], th_value(i, 0)) << i;
        ASSERT_EQ(d[i], th_value(i, 4)) << i;
    }
    const auto kinds = f.energy_kinds();
    const auto et = f.energy_time();
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        const auto e = f.energy(kinds[k]);
        ASSERT_EQ(e.size(), et.size());
        for (std::size_t i = 0; i < e.size(); ++i) ASSERT_EQ(e[i], energy_value(i, k)) << kinds[k] << " " << i;
    }
    const auto kt = f.kinematics_time();
    const auto nodes = f.read_doubles("/kinematics/node_coordinates");
    const auto shape = f.shape("/kinematics/node_coordinates");
    ASSERT_EQ(shape.size(), 3u);
    ASSERT_GE(shape[0], kt.size());
    for (std::size_t fr = 0; fr < kt.size(); ++fr) {
        ASSERT_EQ(kt[fr], t_of(fr * 10));
        for (std::size_t nd = 0; nd < shape[1]; ++nd)
            for (std::size_t c = 0; c < 3; ++c)
                ASSERT_EQ(nodes[(fr * shape[1] + nd) * 3 + c], node_value(fr, nd, c)) << fr << " " << nd;
    }
}

// h5py, independently of our reader: every visible sample has exactly the written value.
int h5py_values_ok(const fs::path& dir, const std::string& file, std::size_t min_samples) {
    const fs::path script = dir / "values.py";
    std::ofstream(script) << R"(import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r", swmr=True)
t = f["time_history/time"][()]
n = t.size
i = np.arange(n, dtype=np.float64)
assert n >= int(sys.argv[2]), f"{n} samples < {sys.argv[2]}"
assert np.array_equal(t, i * 1e-4), "time differs"
h = f["time_history/HEAD_ACC"][:n]
for c in range(4):
    assert np.array_equal(h[:, c], i + 0.125 * c), f"HEAD_ACC column {c} differs"
assert np.array_equal(f["time_history/RIB_DEFL"][:n, 0], i + 0.125 * 4), "RIB_DEFL differs"
assert f["run"].attrs["status"] == sys.argv[3], f["run"].attrs["status"]
print("h5py: values ok,", n, "samples")
)";
    return run(python + " " + quote(script.string()) + " " + quote(file) + " " + std::to_string(min_samples) + " " +
               (min_samples > 0 ? "running" : "completed"));
}

RunInfo info_for(const fs::path& dir) {
    const fs::path deck = dir / "deck.xml";
    std::ofstream(deck) << "<MADYMO/>\n";
    return RunInfo{deck.string(), sha256_file(deck.string()), "test-1.2.3"};
}

}  // namespace

// ---------------------------------------------------------------------------------
TEST(Sha256, Fips180Vectors) {
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmn"
                         "opqrstnopqrstu"),
              "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
    Sha256 h;  // one million 'a', fed in uneven pieces
    const std::string piece(997, 'a');
    std::size_t left = 1000000;
    while (left > 0) {
        const std::size_t n = std::min(left, piece.size());
        h.update(std::string_view(piece.data(), n));
        left -= n;
    }
    EXPECT_EQ(h.finish_hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShotAtEverySplit) {
    std::string msg;
    for (int i = 0; i < 130; ++i) msg.push_back(char('A' + i % 50));
    for (std::size_t len : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 119u, 120u, 128u, 130u}) {
        const std::string m = msg.substr(0, len);
        const std::string whole = sha256_hex(m);
        for (std::size_t split = 0; split <= len; ++split) {
            Sha256 h;
            h.update(std::string_view(m).substr(0, split));
            h.update(std::string_view(m).substr(split));
            ASSERT_EQ(h.finish_hex(), whole) << len << " " << split;
        }
    }
}

TEST(Sha256, FileAndMissingFile) {
    const TestDir td;
    const fs::path& dir = td.path;
    std::ofstream(dir / "a.txt", std::ios::binary) << "abc";
    EXPECT_EQ(sha256_file((dir / "a.txt").string()), sha256_hex("abc"));
    try {
        sha256_file((dir / "missing.xml").string());
        FAIL() << "no UserError";
    } catch (const occ::UserError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.xml"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------------
TEST(H5Writer, RoundTripEveryGroup) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    const RunInfo info = info_for(dir);
    const std::size_t n = 1234;  // not a multiple of anything the writer uses
    {
        Model m;
        RunWriter w(file, info);
        m.declare(w);
        w.set_expected_samples(n);
        w.start();
        Sampler s(w, m);
        for (std::size_t i = 0; i < n; ++i) s.append(w, i);
        w.write_injury("HIC15", 512.5, "1", 0.0123, 0.0273);
        w.write_injury("TTI", 80.0, "g");
        w.write_injury("HIC15", 612.5, "1", 0.0123, 0.0273);  // replaces
        RunStats stats;
        stats.steps = 98765;
        stats.dt_min = 1e-7;
        stats.dt_max = 2.5e-7;
        stats.wall_seconds = 12.5;
        w.complete(stats);
        EXPECT_TRUE(w.finished());
    }
    RunFile f(file);
    EXPECT_FALSE(f.opened_swmr());
    const auto& r = f.run();
    EXPECT_EQ(r.version, "test-1.2.3");
    EXPECT_EQ(r.deck, info.deck);
    EXPECT_EQ(r.deck_sha256, info.deck_sha256);
    EXPECT_EQ(r.deck_sha256.size(), 64u);
    EXPECT_EQ(r.status, "completed");
    EXPECT_EQ(r.message, "");
    EXPECT_EQ(r.wall_seconds, 12.5);
    EXPECT_EQ(r.steps, 98765);
    EXPECT_EQ(r.dt_min, 1e-7);
    EXPECT_EQ(r.dt_max, 2.5e-7);

    const auto& ths = f.time_histories();
    ASSERT_EQ(ths.size(), 2u);
    EXPECT_EQ(ths[0].name, "HEAD_ACC");  // declared order, not name order
    EXPECT_EQ(ths[0].components, (std::vector<std::string>{"X", "Y", "Z", "RES"}));
    EXPECT_EQ(ths[0].unit, "m/s^2");
    EXPECT_EQ(ths[0].signal_type, "acceleration");
    EXPECT_EQ(ths[0].filter, "CFC1000");
    EXPECT_EQ(ths[1].name, "RIB_DEFL");
    EXPECT_EQ(ths[1].components, std::vector<std::string>{"D"});
    EXPECT_EQ(f.time_history("RIB_DEFL").filter, "CFC180");
    EXPECT_EQ(f.samples(), n);
    expect_samples(f, n);

    const auto inj = f.injuries();
    ASSERT_EQ(inj.size(), 2u);
    EXPECT_EQ(inj[0].name, "HIC15");
    EXPECT_EQ(inj[0].value, 612.5);
    EXPECT_EQ(inj[0].unit, "1");
    EXPECT_EQ(inj[0].t1, 0.0123);
    EXPECT_EQ(inj[0].t2, 0.0273);
    EXPECT_EQ(inj[1].name, "TTI");
    EXPECT_EQ(inj[1].value, 80.0);
    EXPECT_EQ(inj[1].unit, "g");
    EXPECT_FALSE(inj[1].t1.has_value());
    EXPECT_FALSE(inj[1].t2.has_value());

    EXPECT_EQ(f.energy_kinds(),
              (std::vector<std::string>{"kinetic", "internal", "hourglass", "contact", "external_work", "total",
                                        "friction"}));
    EXPECT_EQ(f.energy_time().size(), n);

    Model m;
    EXPECT_EQ(f.body_names(), m.bodies);
    EXPECT_EQ(f.kinematics_time().size(), (n + 9) / 10);
    const auto pos = f.read_doubles("/kinematics/body_position");
    const auto quat = f.read_doubles("/kinematics/body_orientation");
    EXPECT_EQ(f.shape("/kinematics/body_position"), (std::vector<std::size_t>{(n + 9) / 10, 2, 3}));
    EXPECT_EQ(f.shape("/kinematics/body_orientation"), (std::vector<std::size_t>{(n + 9) / 10, 2, 4}));
    EXPECT_EQ(pos[(7 * 2 + 1) * 3 + 2], 7.0 + 1.0 + 1.0);  // frame 7, body 1, z
    EXPECT_EQ(quat[(7 * 2 + 1) * 4 + 0], std::cos(0.1 * 8));
    EXPECT_EQ(quat[(7 * 2 + 1) * 4 + 3], std::sin(0.1 * 8));

    EXPECT_EQ(f.n_nodes(), m.n_nodes);
    EXPECT_EQ(f.read_ints("/mesh/node_ids"), m.mesh.node_ids);
    EXPECT_EQ(f.part_names(), m.mesh.part_names);
    const auto blocks = f.mesh_blocks();
    ASSERT_EQ(blocks.size(), 2u);
    EXPECT_EQ(blocks[0].type, "hex8");
    EXPECT_EQ(blocks[0].n_elements, 2u);
    EXPECT_EQ(blocks[0].nodes_per_element, 8u);
    EXPECT_EQ(blocks[1].type, "quad4");
    EXPECT_EQ(f.read_ints("/mesh/hex8/connectivity"), m.mesh.blocks[0].connectivity);
    EXPECT_EQ(f.read_ints("/mesh/quad4/part"), (std::vector<std::int64_t>{1, 1}));
    EXPECT_EQ(f.read_ints("/mesh/quad4/element_ids"), (std::vector<std::int64_t>{11, 12}));

    // h5py: the layout (plain and SWMR open), and the values independently.
    EXPECT_EQ(check_layout(file, "--status completed --min-samples 1234"), 0);
    EXPECT_EQ(check_layout(file, "--swmr"), 0);
    EXPECT_EQ(h5py_values_ok(dir, file, 0), 0);
    EXPECT_TRUE(fs::exists(dir / "run.xdmf"));
}

TEST(H5Writer, EmptyRunHasTheWholeLayout) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "empty.h5").string();
    {
        RunWriter w(file, RunInfo{"deck.xml", "", "0"});
        w.complete();
    }
    RunFile f(file);
    EXPECT_EQ(f.run().status, "completed");
    EXPECT_GE(f.run().wall_seconds, 0.0);
    EXPECT_EQ(f.samples(), 0u);
    EXPECT_TRUE(f.time_histories().empty());
    EXPECT_EQ(f.energy_kinds().size(), 6u);
    EXPECT_TRUE(f.injuries().empty());
    EXPECT_TRUE(f.body_names().empty());
    EXPECT_EQ(f.n_nodes(), 0u);
    EXPECT_EQ(f.shape("/kinematics/node_coordinates"), (std::vector<std::size_t>{0, 0, 3}));
    EXPECT_FALSE(fs::exists(dir / "empty.xdmf"));  // no mesh, no XDMF
    EXPECT_EQ(check_layout(file, "--status completed"), 0);
}

TEST(H5Writer, FlushesEveryOnePercentOfExpectedSamples) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    Model m;
    RunWriter w(file, info_for(dir));
    m.declare(w);
    w.set_expected_samples(1000);  // 1 % = 10 samples
    Sampler s(w, m);
    for (std::size_t i = 0; i < 9; ++i) s.append(w, i);
    EXPECT_EQ(w.flushed_samples(), 0u);
    s.append(w, 9);
    EXPECT_EQ(w.flushed_samples(), 10u);
    for (std::size_t i = 10; i < 25; ++i) s.append(w, i);
    EXPECT_EQ(w.flushed_samples(), 20u);
    // Another process sees exactly the flushed samples while the run goes on.
    EXPECT_EQ(check_layout(file, "--status running --min-samples 20"), 0);
    EXPECT_EQ(h5py_values_ok(dir, file, 20), 0);
    EXPECT_EQ(run(python + " -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r',swmr=True); "
                           "sys.exit(0 if f['time_history/time'].shape==(20,) else 1)\" " + quote(file)),
              0);
    w.flush();
    EXPECT_EQ(w.flushed_samples(), 25u);
    EXPECT_EQ(run(python + " -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r',swmr=True); "
                           "sys.exit(0 if f['time_history/time'].shape==(25,) else 1)\" " + quote(file)),
              0);
    w.set_expected_samples(200);  // 1 % = 2 samples, from now on
    s.append(w, 25);
    EXPECT_EQ(w.flushed_samples(), 25u);
    s.append(w, 26);
    EXPECT_EQ(w.flushed_samples(), 27u);
    w.complete();
    RunFile f(file);
    expect_samples(f, 27);
}

TEST(H5Writer, FlushesWhenABufferIsFullWithoutExpectedSamples) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    RunWriter w(file, RunInfo{});
    w.add_time_history("X", {"V"}, "m", "displacement", "");
    const double v = 1.0;
    std::size_t i = 0;
    for (; w.flushed_samples() == 0 && i < 100000; ++i) w.append_time_history_sample(t_of(i), {&v, 1});
    EXPECT_GT(i, 100u);  // blocks, not samples
    EXPECT_LT(i, 100000u);
    EXPECT_EQ(w.flushed_samples(), i);
    w.complete();
    EXPECT_EQ(RunFile(file).samples(), i);
}

// The crash test of the issue: the child flushes K samples, keeps writing without
// flushing, and kills itself. The file must open (our reader, h5py with and without
// SWMR after recovery) and hold at least the K samples, exactly as written.
TEST(H5Writer, SigkillLeavesEveryFlushedSample) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "killed.h5").string();
    const std::size_t flushed = 300, extra = 9;
    const RunInfo info = info_for(dir);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        try {
            Model m;
            RunWriter w(file, info);
            m.declare(w);
            w.set_expected_samples(1000);  // flushes every 10
            Sampler s(w, m);
            for (std::size_t i = 0; i < flushed; ++i) s.append(w, i);
            w.flush();
            w.write_injury("HIC15", 1.0, "1");
            for (std::size_t i = flushed; i < flushed + extra; ++i) s.append(w, i);  // not flushed
            raise(SIGKILL);
        } catch (...) {
        }
        _exit(3);
    }
    int status = 0;
    ASSERT_TRUE(wait_child(pid, status, 120));
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;

    {
        RunFile f(file);
        EXPECT_TRUE(f.opened_swmr());  // the writer never closed it
        EXPECT_EQ(f.run().status, "running");
        EXPECT_EQ(f.run().message, "");
        EXPECT_GE(f.samples(), flushed);
        EXPECT_LE(f.samples(), flushed + extra);
        expect_samples(f, f.samples());
        EXPECT_TRUE(f.injuries().empty());  // injuries are written on complete/fail
    }
    // h5py: the layout check opens it (SWMR, since a plain open is refused) ...
    EXPECT_EQ(check_layout(file, "--status running --min-samples " + std::to_string(flushed)), 0);
    EXPECT_EQ(check_layout(file, "--swmr --status running --min-samples " + std::to_string(flushed)), 0);
    EXPECT_EQ(h5py_values_ok(dir, file, flushed), 0);
    // ... a plain h5py open is refused until the file is recovered ...
    const std::string plain = python + " -c \"import h5py,sys; h5py.File(sys.argv[1],'r')\" " + quote(file) +
                              " 2>/dev/null";
    EXPECT_NE(run(plain), 0);
    recover_run_file(file);
    EXPECT_EQ(run(plain), 0);
    EXPECT_FALSE(RunFile(file).opened_swmr());
    EXPECT_EQ(check_layout(file, "--status running --min-samples " + std::to_string(flushed)), 0);
    // ... and then ParaView's XDMF can be made for it.
    EXPECT_EQ(write_xdmf(file), (dir / "killed.xdmf").string());
    EXPECT_EQ(check_layout(file), 0);
}

// Killed at arbitrary moments while flushing all the time: whatever moment, the file
// opens and every time vector counts complete, exact rows.
TEST(H5Writer, SigkillAtArbitraryMomentsLeavesAConsistentFile) {
    const TestDir td;
    const fs::path& dir = td.path;
    for (int attempt = 0; attempt < 4; ++attempt) {
        const std::string file = (dir / ("k" + std::to_string(attempt) + ".h5")).string();
        int pipefd[2];
        ASSERT_EQ(pipe(pipefd), 0);
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            close(pipefd[0]);
            try {
                Model m;
                RunWriter w(file, RunInfo{});
                m.declare(w);
                w.set_expected_samples(100);  // flush every sample
                Sampler s(w, m);
                for (std::size_t i = 0; i < 200000; ++i) {  // bounded, should the parent fail
                    s.append(w, i);
                    if (i == 20) {
                        const char c = 'x';
                        if (write(pipefd[1], &c, 1) != 1) _exit(4);
                    }
                }
            } catch (...) {
            }
            _exit(3);
        }
        close(pipefd[1]);
        const bool reported = read_byte(pipefd[0], pid, 60);  // the child has flushed 21 samples
        close(pipefd[0]);
        if (!reported) {
            int ignored = 0;
            kill(pid, SIGKILL);
            wait_child(pid, ignored, 30);
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(7 * attempt));
        kill(pid, SIGKILL);
        int status = 0;
        ASSERT_TRUE(wait_child(pid, status, 30));   // 4 attempts x 90 s stay inside ctest's 600 s
        ASSERT_TRUE(WIFSIGNALED(status)) << status;
        RunFile f(file);
        EXPECT_EQ(f.run().status, "running");
        EXPECT_GE(f.samples(), 21u);
        expect_samples(f, f.samples());
        EXPECT_EQ(check_layout(file, "--status running --min-samples 21"), 0) << file;
    }
}

TEST(H5Writer, DestructorWithoutCompleteMarksFailed) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    try {
        Model m;
        RunWriter w(file, info_for(dir));
        m.declare(w);
        Sampler s(w, m);
        for (std::size_t i = 0; i < 57; ++i) s.append(w, i);
        w.write_injury("TTI", 3.0, "g");
        throw std::runtime_error("solver blew up");
    } catch (const std::runtime_error&) {
    }
    RunFile f(file);
    EXPECT_FALSE(f.opened_swmr());
    EXPECT_EQ(f.run().status, "failed");
    EXPECT_EQ(f.run().message, "run did not finish");
    expect_samples(f, 57);  // the buffered samples were flushed on the way out
    ASSERT_EQ(f.injuries().size(), 1u);
    EXPECT_EQ(check_layout(file, "--status failed --min-samples 57"), 0);
    EXPECT_TRUE(fs::exists(dir / "run.xdmf"));
}

TEST(H5Writer, FailRecordsMessageAndStats) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    RunWriter w(file, info_for(dir));
    w.add_time_history("F", {"X"}, "N", "force", "");
    const double v = 2.0;
    w.append_time_history_sample(0.0, {&v, 1});
    RunStats st;
    st.steps = 42;
    st.dt_min = 1e-6;
    st.dt_max = 1e-6;
    w.fail("element 12 (part rib_foam) inverted at t = 0.0123 s (deck.xml:40)", st);
    EXPECT_TRUE(w.finished());
    EXPECT_THROW(w.complete(), std::logic_error) ;
    EXPECT_NO_THROW(w.fail("again"));  // a second end is ignored
    RunFile f(file);
    EXPECT_EQ(f.run().status, "failed");
    EXPECT_EQ(f.run().message, "element 12 (part rib_foam) inverted at t = 0.0123 s (deck.xml:40)");
    EXPECT_EQ(f.run().steps, 42);
    EXPECT_EQ(f.run().dt_min, 1e-6);
    EXPECT_EQ(f.component("F", "X"), std::vector<double>{2.0});
}

TEST(H5Writer, MisuseAndBadNames) {
    const TestDir td;
    const fs::path& dir = td.path;
    RunWriter w((dir / "run.h5").string(), RunInfo{});
    EXPECT_THROW(w.add_time_history("A/B", {"X"}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.add_time_history("time", {"X"}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.add_time_history("", {"X"}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.add_time_history("A", {}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.add_time_history("A", {"X Y"}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.add_time_history("A", {"X", "X"}, "m", "", ""), occ::UserError);
    w.add_time_history("A", {"X", "Y"}, "m", "", "");
    EXPECT_THROW(w.add_time_history("A", {"X"}, "m", "", ""), occ::UserError);
    EXPECT_THROW(w.declare_energy({"kinetic"}), occ::UserError);
    EXPECT_THROW(w.write_injury("a/b", 1, ""), occ::UserError);
    Mesh bad;
    bad.node_ids = {1, 2, 3};
    bad.part_names = {"p"};
    bad.blocks = {ElementBlock{"tri3", {0, 1, 3}, {0}, {}}};
    EXPECT_THROW(w.set_mesh(bad), std::invalid_argument);
    bad.blocks = {ElementBlock{"tri6", {0, 1, 2}, {0}, {}}};
    EXPECT_THROW(w.set_mesh(bad), std::invalid_argument);
    const double two[2] = {1, 2};
    EXPECT_THROW(w.append_time_history_sample(0, {two, 1}), std::invalid_argument);
    w.append_time_history_sample(0, two);  // starts the file
    EXPECT_THROW(w.add_time_history("B", {"X"}, "m", "", ""), std::logic_error);
    EXPECT_THROW(w.append_energy(0, {two, 2}), std::invalid_argument);
    w.complete();
    EXPECT_THROW(w.append_time_history_sample(0, two), std::logic_error);

    RunWriter nodes_without_ids((dir / "nodes.h5").string(), RunInfo{});
    nodes_without_ids.declare_kinematics({}, 5);
    EXPECT_THROW(nodes_without_ids.start(), std::invalid_argument);
}

TEST(H5Writer, BadPathsGiveUserErrorNamingTheFile) {
    const TestDir td;
    const fs::path& dir = td.path;
    ::testing::internal::CaptureStderr();
    const std::string nodir = (dir / "no-such-dir" / "run.h5").string();
    try {
        RunWriter w(nodir, RunInfo{});
        FAIL() << "no UserError";
    } catch (const occ::UserError& e) {
        EXPECT_NE(std::string(e.what()).find(nodir), std::string::npos) << e.what();
    }
    try {
        RunWriter w(dir.string(), RunInfo{});  // a directory
        FAIL() << "no UserError";
    } catch (const occ::UserError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
    }
    const std::string stderr_text = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(stderr_text, "") << "HDF5 printed its error stack";
}

TEST(RunFile, ErrorsNameTheFileAndTheObject) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "run.h5").string();
    {
        Model m;
        RunWriter w(file, RunInfo{});
        m.declare(w);
        Sampler s(w, m);
        s.append(w, 0);
        w.complete();
    }
    ::testing::internal::CaptureStderr();
    auto message = [](auto&& f) -> std::string {
        try {
            f();
        } catch (const occ::UserError& e) {
            return e.what();
        }
        return "(no UserError)";
    };
    const std::string missing = (dir / "missing.h5").string();
    EXPECT_NE(message([&] { RunFile f(missing); }).find(missing), std::string::npos);
    std::ofstream(dir / "text.h5") << "not hdf5\n";
    const std::string text = (dir / "text.h5").string();
    EXPECT_NE(message([&] { RunFile f(text); }).find(text), std::string::npos);

    RunFile f(file);
    const std::string m1 = message([&] { f.component("HEAD_AC", "X"); });
    EXPECT_NE(m1.find(file), std::string::npos) << m1;
    EXPECT_NE(m1.find("'HEAD_AC'"), std::string::npos) << m1;
    EXPECT_NE(m1.find("closest: 'HEAD_ACC'"), std::string::npos) << m1;
    const std::string m2 = message([&] { f.series("HEAD_ACC", "W"); });
    EXPECT_NE(m2.find("X Y Z RES"), std::string::npos) << m2;
    const std::string m3 = message([&] { f.read_doubles("/kinematics/nope"); });
    EXPECT_NE(m3.find(file), std::string::npos) << m3;
    EXPECT_NE(m3.find("/kinematics/nope"), std::string::npos) << m3;
    const std::string m4 = message([&] { f.read_doubles("/nogroup/x"); });
    EXPECT_NE(m4.find("/nogroup/x"), std::string::npos) << m4;
    const std::string m5 = message([&] { f.energy("kinetik"); });
    EXPECT_NE(m5.find("'kinetic'"), std::string::npos) << m5;
    EXPECT_FALSE(f.exists("/nogroup/x"));
    EXPECT_TRUE(f.exists("/mesh/hex8/connectivity"));
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "HDF5 printed its error stack";
}

TEST(RunFile, ClosestNames) {
    const std::vector<std::string> names{"HEAD_ACC", "T1_ACC", "PELVIS_ACC", "RIB_DEFL_UP"};
    EXPECT_EQ(detail::closest_names("head_acc", names, 1), "'HEAD_ACC'");
    EXPECT_EQ(detail::closest_names("RIB_DEFL", names, 2).rfind("'RIB_DEFL_UP'", 0), 0u);
}

// ---------------------------------------------------------------------------------
TEST(Xdmf, DescribesEveryFrameAndReferencesTheH5) {
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "sled.h5").string();
    {
        Model m;
        RunWriter w(file, RunInfo{});
        m.declare(w);
        Sampler s(w, m);
        for (std::size_t i = 0; i < 31; ++i) s.append(w, i);  // frames at 0, 10, 20, 30
        w.complete();
    }
    const std::string x = read_text(dir / "sled.xdmf");
    EXPECT_NE(x.find("<Xdmf Version=\"3.0\">"), std::string::npos);
    EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
    std::size_t times = 0;
    for (std::size_t p = x.find("<Time "); p != std::string::npos; p = x.find("<Time ", p + 1)) ++times;
    EXPECT_EQ(times, 4u);
    EXPECT_NE(x.find("<Time Value=\"0.003\"/>"), std::string::npos) << x;
    EXPECT_NE(x.find("TopologyType=\"Hexahedron\" NumberOfElements=\"2\""), std::string::npos);
    EXPECT_NE(x.find("TopologyType=\"Quadrilateral\" NumberOfElements=\"2\""), std::string::npos);
    EXPECT_NE(x.find("sled.h5:/mesh/hex8/connectivity"), std::string::npos);
    // frame 3 of [4, 12, 3], in XDMF 3's subset syntax start:stride:count:dataspace
    EXPECT_NE(x.find(">sled.h5:/kinematics/node_coordinates|3 0 0:1 1 1:1 12 3:4 12 3<"), std::string::npos) << x;
    EXPECT_EQ(x.find(dir.string()), std::string::npos);  // relative: the pair can move
    EXPECT_EQ(check_layout(file), 0);                    // checks every DataItem against the h5

    // A single element type: one uniform grid per frame.
    const std::string one = (dir / "one.h5").string();
    {
        Model m;
        m.mesh.blocks.resize(1);
        RunWriter w(one, RunInfo{});
        m.declare(w);
        Sampler s(w, m);
        s.append(w, 0);
        w.complete();
    }
    const std::string y = read_text(dir / "one.xdmf");
    EXPECT_EQ(y.find("CollectionType=\"Spatial\""), std::string::npos);
    EXPECT_EQ(check_layout(one), 0);
}

// Fields sampled with the kinematics (OUTPUT_FE ELEMENT_STRESS=ON writes /fe/<OUTPUT>/<type>/*):
// their rows land in [frames, elements(, k)] datasets, flushed with the kinematics (their time
// vector is /kinematics/time), and the .xdmf gives each as cell data of its type's grid.
TEST(Xdmf, KinematicsFieldsAreCellAttributesOfEveryFrame) {
    const TestDir td;
    const std::string file = (td.path / "fields.h5").string();
    {
        Model m;
        RunWriter w(file, RunInfo{});
        m.declare(w);
        EXPECT_EQ(w.add_kinematics_field("/fe/S/hex8/stress", 2, 6, "Pa", {{"components", "XX YY ZZ XY YZ ZX"}}), 0u);
        EXPECT_EQ(w.add_kinematics_field("/fe/S/hex8/von_mises", 2, 0, "Pa"), 12u);
        EXPECT_EQ(w.add_kinematics_field("/fe/S/quad4/von_mises", 2, 0, "Pa"), 14u);
        w.set_group_attribute("/fe/S", "time", "/kinematics/time");
        w.set_group_attribute("/fe/S", "parts", "rib_foam skin");
        EXPECT_THROW(w.add_kinematics_field("/kinematics/x", 2, 0, "m"), std::invalid_argument);
        EXPECT_THROW(w.add_kinematics_field("/fe/S/hex8/stress", 2, 6, "Pa"), occ::UserError);
        EXPECT_EQ(w.kinematics_field_values(), 16u);
        Sampler s(w, m);
        s.fields.assign(16, 0.0);
        for (std::size_t i = 0; i < 31; ++i) s.append(w, i);   // frames 0..3, fields frame * 100 + k
        EXPECT_THROW(w.append_kinematics(t_of(40), s.pos, s.quat, s.nodes, std::vector<double>(3)),
                     std::invalid_argument);
        w.complete();
    }
    EXPECT_EQ(check_layout(file), 0);
    RunFile f(file);
    const auto vm = f.read_doubles("/fe/S/quad4/von_mises");
    ASSERT_EQ(vm.size(), 8u);
    EXPECT_EQ(vm[7], 315.0);   // frame 3, field value 15
    EXPECT_EQ(f.shape("/fe/S/hex8/stress"), (std::vector<std::size_t>{4, 2, 6}));
    EXPECT_EQ(f.shape("/fe/S/quad4/von_mises"), (std::vector<std::size_t>{4, 2}));
    const auto members = f.members("/fe/S");
    ASSERT_EQ(members.size(), 2u);
    EXPECT_EQ(members[0].name, "hex8");
    EXPECT_FALSE(members[0].dataset);
    const std::string x = read_text(td.path / "fields.xdmf");
    EXPECT_NE(x.find("<Attribute Name=\"S/stress\" AttributeType=\"Matrix\" Center=\"Cell\">"), std::string::npos) << x;
    EXPECT_NE(x.find(">fields.h5:/fe/S/hex8/stress|3 0 0:1 1 1:1 2 6:4 2 6<"), std::string::npos) << x;
    EXPECT_NE(x.find(">fields.h5:/fe/S/quad4/von_mises|2 0:1 1:1 2:4 2<"), std::string::npos) << x;
}

// The values of the fields, frame by frame, through append_kinematics.
TEST(RunWriter, KinematicsFieldsRoundTrip) {
    const TestDir td;
    const std::string file = (td.path / "f.h5").string();
    {
        RunWriter w(file, RunInfo{});
        Mesh mesh;
        mesh.node_ids = {1, 2};
        mesh.part_names = {"p"};
        mesh.blocks = {ElementBlock{"bar2", {0, 1}, {0}, {7}}};
        w.declare_kinematics({}, 2);
        w.set_mesh(mesh);
        w.add_kinematics_field("/fe/T/bar2/stress", 1, 6, "Pa", {{"components", "XX YY ZZ XY YZ ZX"}});
        w.add_kinematics_field("/fe/T/bar2/von_mises", 1, 0, "Pa");
        w.set_group_attribute("/fe/T", "time", "/kinematics/time");
        w.set_group_attribute("/fe/T", "parts", "p");
        for (std::size_t i = 0; i < 2000; ++i) {   // more frames than one buffer holds
            const double nodes[6] = {0, 0, 0, 1, 0, 0};
            std::vector<double> fields(7);
            for (std::size_t k = 0; k < 7; ++k) fields[k] = double(i) + 0.125 * double(k);
            w.append_kinematics(double(i), {}, {}, nodes, fields);
        }
        w.complete();
    }
    RunFile f(file);
    const auto s = f.read_doubles("/fe/T/bar2/stress"), vm = f.read_doubles("/fe/T/bar2/von_mises");
    ASSERT_EQ(s.size(), 2000u * 6);
    ASSERT_EQ(vm.size(), 2000u);
    for (std::size_t i = 0; i < 2000; ++i) {
        for (std::size_t k = 0; k < 6; ++k) ASSERT_EQ(s[6 * i + k], double(i) + 0.125 * double(k)) << i;
        ASSERT_EQ(vm[i], double(i) + 0.75) << i;
    }
    EXPECT_EQ(check_layout(file), 0);
}

// ParaView itself, where it is installed (Debian package paraview): its Xdmf3 reader
// must give every frame with the coordinates written.
TEST(Xdmf, ParaViewReadsEveryFrame) {
    if (!fs::exists("/usr/bin/pvpython")) GTEST_SKIP() << "pvpython not installed (apt-get install paraview)";
    const TestDir td;
    const fs::path& dir = td.path;
    const std::string file = (dir / "pv.h5").string();
    {
        Model m;
        RunWriter w(file, RunInfo{});
        m.declare(w);
        Sampler s(w, m);
        for (std::size_t i = 0; i < 31; ++i) s.append(w, i);  // frames 0..3
        w.complete();
    }
    const fs::path script = dir / "pv.py";
    std::ofstream(script) << R"(import sys
from paraview.simple import Xdmf3ReaderS, servermanager
r = Xdmf3ReaderS(FileName=[sys.argv[1]])
r.UpdatePipelineInformation()
times = list(r.TimestepValues)
assert times == [0.0, 0.001, 0.002, 0.003], times
def leaves(d, out):
    if d.IsA("vtkMultiPieceDataSet"):
        for i in range(d.GetNumberOfPieces()): leaves(d.GetPiece(i), out)
    elif d.IsA("vtkMultiBlockDataSet"):
        for i in range(d.GetNumberOfBlocks()): leaves(d.GetBlock(i), out)
    else:
        out.append(d)
for frame, t in enumerate(times):
    r.UpdatePipeline(t)
    blocks = []
    leaves(servermanager.Fetch(r), blocks)
    assert sorted(b.GetNumberOfCells() for b in blocks) == [2, 2], "cells"
    for b in blocks:
        assert b.GetNumberOfPoints() == 12, f"frame {frame}: {b.GetNumberOfPoints()} points"
        for n in range(12):
            p = b.GetPoint(n)
            want = [frame + 0.25 * n + 0.0625 * c for c in range(3)]
            assert all(abs(p[c] - want[c]) < 1e-12 for c in range(3)), (frame, n, p, want)
        assert b.GetCellData().GetArray("part") is not None, "part"
        assert b.GetPointData().GetArray("node_id") is not None, "node_id"
print("paraview: ok")
)";
    const fs::path log = dir / "pv.log";
    EXPECT_EQ(run("/usr/bin/pvpython " + quote(script.string()) + " " + quote((dir / "pv.xdmf").string()) + " > " +
                  quote(log.string()) + " 2>&1"),
              0)
        << read_text(log);
}

TEST(Xdmf, StaleFileRemovedAndNoneWithoutMesh) {
    const TestDir td;
    const fs::path& dir = td.path;
    std::ofstream(dir / "run.xdmf") << "stale";
    const std::string file = (dir / "run.h5").string();
    {
        RunWriter w(file, RunInfo{});
        EXPECT_FALSE(fs::exists(dir / "run.xdmf"));
        w.declare_kinematics({"b"}, 0);
        const double p[3] = {0, 0, 0}, q[4] = {1, 0, 0, 0};
        w.append_kinematics(0.0, p, q, {});
        w.complete();
    }
    EXPECT_FALSE(fs::exists(dir / "run.xdmf"));
    EXPECT_EQ(write_xdmf(file), "");
    EXPECT_EQ(xdmf_path_for("/a/b/run.h5"), "/a/b/run.xdmf");
    EXPECT_EQ(check_layout(file), 0);
}
