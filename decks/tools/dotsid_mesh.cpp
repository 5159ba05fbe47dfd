// dotsid_mesh: writes the finite-element meshes of the hybrid DoTSID, of the linear guided
// impactor (LGI), of the sled barrier's foam blocks and the NULL geometry of the dummy's rigid parts as MADYMO_INCLUDE files: node and element tables and the GROUP_FE node sets
// the decks support or load. Materials, properties, parts' physics and supports are in the
// decks (decks/dotsid/dotsid_dummy.xml, decks/lgi/lgi_impactor.xml); this program owns only
// geometry. Every dimension is documented in docs/dotsid.md section 9; each mesh is written in
// the frame of the body it belongs to (the FE_MODEL's CRDSYS_OBJECT_1.MB places it there).
//
//   dotsid_mesh OUTDIR        writes OUTDIR/dotsid/mesh/*.xml, OUTDIR/lgi/mesh/*.xml, OUTDIR/sled/mesh/*.xml and
//                             OUTDIR/vehicle/mesh/*.xml
//
// The committed meshes are its output for OUTDIR = decks/; a test (tests/decks) regenerates them
// and checks they are identical, byte for byte.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct P3 {
    double x = 0, y = 0, z = 0;
};

// One FE part's elements in a mesh file: HEXA8 or QUAD4 rows with the part's id.
struct Mesh {
    std::vector<P3> nodes;
    std::vector<std::array<int, 8>> hexa;     // 0-based node indices, MADYMO / LS-DYNA order
    std::vector<int> hexa_part;
    std::vector<std::array<int, 4>> quad;
    std::vector<int> quad_part;
    std::vector<std::pair<std::string, std::vector<int>>> node_sets;   // GROUP_FE name, sorted indices
};

// A structured block of hexahedra on grid lines xs, ys, zs (in the block's parameter space),
// mapped by `map` and keeping the cells `keep` accepts. Only nodes of kept cells are created.
struct Block {
    std::vector<double> xs, ys, zs;
    std::vector<int> index;   // grid node -> mesh node, -1 where no kept cell touches
    int nx() const { return static_cast<int>(xs.size()); }
    int ny() const { return static_cast<int>(ys.size()); }
    int nz() const { return static_cast<int>(zs.size()); }
    int grid(int i, int j, int k) const { return i + nx() * (j + ny() * k); }
    int node(int i, int j, int k) const { return index[static_cast<size_t>(grid(i, j, k))]; }
};

// n equal cells from a to b: n + 1 grid lines (appended, without repeating a already there).
void lines(std::vector<double>& v, double a, double b, int n) {
    for (int i = v.empty() ? 0 : 1; i <= n; ++i) v.push_back(a + (b - a) * i / n);
}

Block hex_block(Mesh& m, std::vector<double> xs, std::vector<double> ys, std::vector<double> zs, int part,
                const std::function<bool(double, double, double)>& keep,
                const std::function<P3(double, double, double)>& map) {
    Block b{std::move(xs), std::move(ys), std::move(zs), {}};
    b.index.assign(static_cast<size_t>(b.nx() * b.ny() * b.nz()), -1);
    std::vector<std::array<int, 3>> cells;
    for (int k = 0; k + 1 < b.nz(); ++k)
        for (int j = 0; j + 1 < b.ny(); ++j)
            for (int i = 0; i + 1 < b.nx(); ++i) {
                const double cx = 0.5 * (b.xs[i] + b.xs[i + 1]), cy = 0.5 * (b.ys[j] + b.ys[j + 1]),
                             cz = 0.5 * (b.zs[k] + b.zs[k + 1]);
                if (keep(cx, cy, cz)) cells.push_back({i, j, k});
            }
    // Nodes numbered in grid order (k slowest): node sets of one face come out as ranges.
    std::vector<char> used(b.index.size(), 0);
    for (const auto& c : cells)
        for (int dk = 0; dk < 2; ++dk)
            for (int dj = 0; dj < 2; ++dj)
                for (int di = 0; di < 2; ++di) used[static_cast<size_t>(b.grid(c[0] + di, c[1] + dj, c[2] + dk))] = 1;
    for (int k = 0; k < b.nz(); ++k)
        for (int j = 0; j < b.ny(); ++j)
            for (int i = 0; i < b.nx(); ++i)
                if (used[static_cast<size_t>(b.grid(i, j, k))]) {
                    b.index[static_cast<size_t>(b.grid(i, j, k))] = static_cast<int>(m.nodes.size());
                    m.nodes.push_back(map(b.xs[i], b.ys[j], b.zs[k]));
                }
    for (const auto& c : cells) {
        const int i = c[0], j = c[1], k = c[2];
        m.hexa.push_back({b.node(i, j, k), b.node(i + 1, j, k), b.node(i + 1, j + 1, k), b.node(i, j + 1, k),
                          b.node(i, j, k + 1), b.node(i + 1, j, k + 1), b.node(i + 1, j + 1, k + 1), b.node(i, j + 1, k + 1)});
        m.hexa_part.push_back(part);
    }
    return b;
}

// The mesh nodes whose block parameters (x, y, z) satisfy `in`, sorted.
std::vector<int> block_nodes(const Block& b, const std::function<bool(double, double, double)>& in) {
    std::vector<int> out;
    for (int k = 0; k < b.nz(); ++k)
        for (int j = 0; j < b.ny(); ++j)
            for (int i = 0; i < b.nx(); ++i) {
                const int n = b.node(i, j, k);
                if (n >= 0 && in(b.xs[i], b.ys[j], b.zs[k])) out.push_back(n);
            }
    std::sort(out.begin(), out.end());
    return out;
}

// The hexahedra's faces that no other hexahedron shares and that `want` accepts (by the face's
// centre in block parameters), as quadrilaterals ordered outward, with part `part`.
void skin(Mesh& m, const Block& b, int part, const std::function<bool(double, double, double)>& want) {
    // Faces of cell (i, j, k) by the neighbour offset; corners listed counter-clockwise seen
    // from outside (the outward normal by the right-hand rule).
    struct Face {
        int di, dj, dk;
        std::array<std::array<int, 3>, 4> c;
    };
    static const Face faces[6] = {
        {-1, 0, 0, {{{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}}},
        {+1, 0, 0, {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}},
        {0, -1, 0, {{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}},
        {0, +1, 0, {{{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}}}},
        {0, 0, -1, {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}}},
        {0, 0, +1, {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}},
    };
    auto cell_kept = [&](int i, int j, int k) {
        if (i < 0 || j < 0 || k < 0 || i + 1 >= b.nx() || j + 1 >= b.ny() || k + 1 >= b.nz()) return false;
        for (int dk = 0; dk < 2; ++dk)
            for (int dj = 0; dj < 2; ++dj)
                for (int di = 0; di < 2; ++di)
                    if (b.node(i + di, j + dj, k + dk) < 0) return false;
        return true;
    };
    // A cell is kept when all its corners exist and it was a block cell; corners existing around
    // a removed cell (the core) do not make it a cell: look the cell up among the hexahedra.
    std::map<std::array<int, 8>, bool> is_hexa;
    for (const auto& h : m.hexa) is_hexa[h] = true;
    auto cell = [&](int i, int j, int k) {
        if (!cell_kept(i, j, k)) return false;
        const std::array<int, 8> h{b.node(i, j, k), b.node(i + 1, j, k), b.node(i + 1, j + 1, k), b.node(i, j + 1, k),
                                   b.node(i, j, k + 1), b.node(i + 1, j, k + 1), b.node(i + 1, j + 1, k + 1),
                                   b.node(i, j + 1, k + 1)};
        return is_hexa.count(h) > 0;
    };
    for (int k = 0; k + 1 < b.nz(); ++k)
        for (int j = 0; j + 1 < b.ny(); ++j)
            for (int i = 0; i + 1 < b.nx(); ++i) {
                if (!cell(i, j, k)) continue;
                for (const Face& f : faces) {
                    if (cell(i + f.di, j + f.dj, k + f.dk)) continue;
                    double cx = 0, cy = 0, cz = 0;
                    std::array<int, 4> q{};
                    for (int c = 0; c < 4; ++c) {
                        const int a = i + f.c[c][0], bb = j + f.c[c][1], cc = k + f.c[c][2];
                        q[c] = b.node(a, bb, cc);
                        cx += 0.25 * b.xs[a], cy += 0.25 * b.ys[bb], cz += 0.25 * b.zs[cc];
                    }
                    if (!want(cx, cy, cz)) continue;
                    m.quad.push_back(q);
                    m.quad_part.push_back(part);
                }
            }
}

// A flat rectangle of quadrilaterals in the x-z plane at y = 0, normal -y (towards the
// dummy's left side, which the impactor strikes), nx x nz cells.
void plate(Mesh& m, double width, double height, int nx, int nz, int part) {
    const int first = static_cast<int>(m.nodes.size());
    for (int k = 0; k <= nz; ++k)
        for (int i = 0; i <= nx; ++i) m.nodes.push_back({width * (i / double(nx) - 0.5), 0, height * (k / double(nz) - 0.5)});
    auto n = [&](int i, int k) { return first + i + (nx + 1) * k; };
    // (P2 - P1) x (P4 - P1) = x x z = -y
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            m.quad.push_back({n(i, k), n(i + 1, k), n(i + 1, k + 1), n(i, k + 1)});
            m.quad_part.push_back(part);
        }
}

std::string num(double v) {
    if (std::fabs(v) < 5e-13) v = 0;   // no "-0.000000"
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return buf;
}

// "1:5 8 10:12": sorted ids as ranges (1-based).
std::string id_list(const std::vector<int>& nodes) {
    std::string s;
    for (size_t a = 0; a < nodes.size();) {
        size_t b = a;
        while (b + 1 < nodes.size() && nodes[b + 1] == nodes[b] + 1) ++b;
        s += (s.empty() ? "" : " ") + std::to_string(nodes[a] + 1) + (b > a ? ":" + std::to_string(nodes[b] + 1) : "");
        a = b + 1;
    }
    return s;
}

void write(const std::filesystem::path& path, const std::string& what, const Mesh& m) {
    std::filesystem::create_directories(path.parent_path());
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!--\n  " << what << "\n"
      << "  Generated by decks/tools/dotsid_mesh.cpp (build target dotsid_mesh): do not edit by hand;\n"
      << "  change the generator and run `build/release/dotsid_mesh decks`. Dimensions: docs/dotsid.md section 9.\n"
      << "  " << m.nodes.size() << " nodes, " << m.hexa.size() << " HEXA8, " << m.quad.size() << " QUAD4.\n-->\n"
      << "<MADYMO_INCLUDE RELEASE=\"R2021\">\n"
      << "  <TABLE TYPE=\"COORDINATE.CARTESIAN\">\n  <![CDATA[\n    | ID X Y Z |\n";
    for (size_t i = 0; i < m.nodes.size(); ++i)
        o << "    " << i + 1 << " " << num(m.nodes[i].x) << " " << num(m.nodes[i].y) << " " << num(m.nodes[i].z) << "\n";
    o << "  ]]>\n  </TABLE>\n";
    int id = 1;
    if (!m.hexa.empty()) {
        o << "  <TABLE TYPE=\"ELEMENT.HEXA8\">\n  <![CDATA[\n    | ID PART N1 N2 N3 N4 N5 N6 N7 N8 |\n";
        for (size_t e = 0; e < m.hexa.size(); ++e, ++id) {
            o << "    " << id << " " << m.hexa_part[e];
            for (int n : m.hexa[e]) o << " " << n + 1;
            o << "\n";
        }
        o << "  ]]>\n  </TABLE>\n";
    }
    if (!m.quad.empty()) {
        o << "  <TABLE TYPE=\"ELEMENT.QUAD4\">\n  <![CDATA[\n    | ID PART N1 N2 N3 N4 |\n";
        for (size_t e = 0; e < m.quad.size(); ++e, ++id) {
            o << "    " << id << " " << m.quad_part[e];
            for (int n : m.quad[e]) o << " " << n + 1;
            o << "\n";
        }
        o << "  ]]>\n  </TABLE>\n";
    }
    for (const auto& [name, nodes] : m.node_sets)
        o << "  <GROUP_FE NAME=\"" << name << "\" NODE_LIST=\"" << id_list(nodes) << "\"/>\n";
    o << "</MADYMO_INCLUDE>\n";
    std::ofstream f(path, std::ios::binary);
    f << o.str();
    if (!f) throw std::runtime_error("cannot write " + path.string());
}

bool near(double a, double b) { return std::fabs(a - b) < 1e-9; }
bool within(double v, double a, double b) { return v > a - 1e-9 && v < b + 1e-9; }

// ---------------------------------------------------------------------------------------
// Pelvis (Pelvis_bod frame: origin at the H-point, x forward, y left, z up; the seat surface
// at z = -H_POINT_Z). The flesh is a bowl around the pelvis bone: an outer block with the bone's
// box hollowed out of it, open at the top, where the lumbar spine comes in. (Its vertical edges
// are square: rounding the plan to a superellipse by a radial map left the corner elements at a
// scaled Jacobian of 0.19 to 0.41; a rounded corner needs its own block of the mesh.) Part 1 PelvisFlesh (HEXA8), part 2 PelvisOutsideSkin (QUAD4 on
// the outer faces: sides and seat, not the top rim). Node set PelvisBone_nod: the bone's faces
// (supported on the pelvis).
// ---------------------------------------------------------------------------------------
Mesh pelvis() {
    // The skin's outer face on the seat: its mid-surface half its 2 mm thickness above it.
    const double seat = -0.086 + 0.001, top = 0.100;       // H_POINT_Z below; iliac crest height
    const double x0 = -0.150, x1 = 0.110, y1 = 0.180;      // buttock to thigh root; 0.36 m hip breadth
    const double bx0 = -0.110, bx1 = 0.070, by1 = 0.130, bz0 = -0.046;   // bone box: flesh 40 / 50 / 40 mm
    std::vector<double> xs, ys, zs;
    lines(xs, x0, bx0, 2), lines(xs, bx0, bx1, 9), lines(xs, bx1, x1, 2);
    lines(ys, -y1, -by1, 3), lines(ys, -by1, by1, 13), lines(ys, by1, y1, 3);
    lines(zs, seat, bz0, 2), lines(zs, bz0, top, 7);
    auto in_bone = [=](double x, double y, double z) { return within(x, bx0, bx1) && within(y, -by1, by1) && z > bz0 - 1e-9; };
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [&](double x, double y, double z) { return !in_bone(x, y, z); },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    skin(m, blk, 2, [&](double x, double y, double z) {
        return !near(z, top) && !in_bone(x, y, z);   // outer faces only: not the top rim, not the bone's
    });
    m.node_sets.push_back({"PelvisBone_nod", block_nodes(blk, in_bone)});
    return m;
}

// Rib pads (Ribs_L_bod frame: origin at the clevis pin on the rib cage's left side, axes of the
// thoracic spine). A 25 mm foam slab on the outside of the left ribs, 240 mm front to back and
// 200 mm high about the damper axis. Part 1 RibPads. Node set RibPads_inner_nod: the face on
// the ribs (supported).
Mesh rib_pads() {
    const double y0 = 0.010, y1 = 0.035;
    std::vector<double> xs, ys, zs;
    lines(xs, -0.100, 0.140, 20), lines(ys, y0, y1, 2), lines(zs, -0.100, 0.100, 16);
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [](double, double, double) { return true; },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    m.node_sets.push_back({"RibPads_inner_nod", block_nodes(blk, [=](double, double y, double) { return near(y, y0); })});
    return m;
}

// Left arm foam (Thorax_bod frame), 1 mm off the rib pads (two coincident faces would leave the
// contact to choose between a face and its edges). 80 mm wide, 160 mm front to back, from the thorax-lumbar
// adaptor's height up to the shoulder (293 mm: 3.75 l at 40 kg/m^3 is the table's 0.150 kg).
// Part 1 ArmFoam. Node set ArmFoam_strap_nod: the top's two inner rows, where the jacket's arm
// pocket holds it (supported on the thorax).
Mesh arm_foam() {
    const double y0 = 0.186, y1 = 0.266, z1 = 0.293;
    std::vector<double> xs, ys, zs;
    lines(xs, -0.060, 0.100, 10), lines(ys, y0, y1, 5), lines(zs, 0.0, z1, 18);
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [](double, double, double) { return true; },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    m.node_sets.push_back({"ArmFoam_strap_nod", block_nodes(blk, [=](double, double y, double z) {
                               return near(z, z1) && y < y0 + 0.016 + 1e-9;
                           })});
    return m;
}

// LGI plates (each in its plate body's frame: centre of the face, normal -y). NULL geometry.
Mesh lgi_plate(double width, double height, int nx, int nz) {
    Mesh m;
    plate(m, width, height, nx, nz, 1);
    std::vector<int> all(m.nodes.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    m.node_sets.push_back({"Plate_nod", all});
    return m;
}


// ---------------------------------------------------------------------------------------
// Vehicle door interior (decks/vehicle/, docs/dotsid.md section 16.1), in the door's frame,
// which starts as the vehicle's seat frame (origin on the seat surface under the H-point, x
// forward, y to the struck side, z up).
// The trim: a 30 mm foam layer (3 cells of 10 mm) from its inner face y = 0.386 (120 mm outboard
// of the arm foam's outer face, 0.266) to the door's inner panel at y = 0.416, 600 mm front to
// back (x -0.30 .. 0.30) and from 50 mm under the seat to the beltline at 0.600 (cells of
// 25 mm). Part 1 DoorTrim. Node set DoorPanel_nod: its back face (supported on the door).
// ---------------------------------------------------------------------------------------
Mesh door_trim() {
    const double y_trim = 0.386, y_panel = 0.416;
    std::vector<double> xs, ys, zs;
    lines(xs, -0.300, 0.300, 24), lines(ys, y_trim, y_panel, 3), lines(zs, -0.050, 0.600, 26);
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [](double, double, double) { return true; },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    m.node_sets.push_back({"DoorPanel_nod", block_nodes(blk, [=](double, double y, double) { return near(y, y_panel); })});
    return m;
}

// The armrest's face (its pelvis pad under it), a rigid face on the armrest body (NULL geometry,
// as the LGI plates), normal -y, at y = 0.261 (80 mm from the pelvis skin's outer face, 0.181),
// x -0.100 .. 0.050 (the LGI and EBS pelvis plate's span) and z -0.050 .. 0.175 (from the trim's
// bottom to 11 mm under the pelvis flesh's top rim), cells of 25 mm. Its crush is the armrest
// body's joint characteristic (decks/vehicle/vehicle_env.xml). Part 1. Node set Armrest_nod: all.
Mesh armrest_face() {
    Mesh m;
    plate(m, 0.150, 0.225, 6, 9, 1);
    for (P3& p : m.nodes) p.x += -0.025, p.y += 0.261, p.z += 0.0625;
    std::vector<int> all(m.nodes.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    m.node_sets.push_back({"Armrest_nod", all});
    return m;
}

// ---------------------------------------------------------------------------------------
// Abdominal insert (Pelvis_bod frame, as the pelvis; docs/dotsid.md section 9.6). A foam block
// between the top of the pelvis (z = 0.100, the iliac crest) and the thorax-lumbar adaptor
// (0.219 above the H-point at the back, tilted 5 deg with the thorax), with a vertical hole for
// the lumbar column (radius 38 mm about x = -0.030): the insert wraps round the spine and is
// retained by it, the pelvis below and the rib cage's bottom above (contacts in the dummy
// deck; it is supported on nothing, thesis 2.2.2, 3.3.2). 182 mm front to back (x -0.111 ..
// 0.071: the pelvis bone's depth), 339 mm wide (its skin's outer face 11 mm inside the pelvis
// skin's sides), 103 mm high (z 0.1005 .. 0.2035: the skin's mid-surface 0.5 mm above the
// pelvis' top, 6 mm under the thorax's bottom at the back). Hole 82 x 82 mm about the column.
// Part 1 AbdomenFoam (HEXA8), part 2 AbdomenSkin (QUAD4, every outer face, the hole's too).
// ---------------------------------------------------------------------------------------
Mesh abdomen() {
    const double x0 = -0.111, hx0 = -0.071, hx1 = 0.011, x1 = 0.071;   // back wall 40, hole 82, front 60 mm
    const double y1 = 0.1695, hy = 0.041;
    const double z0 = 0.1005, z1 = 0.2035;
    std::vector<double> xs, ys, zs;
    lines(xs, x0, hx0, 2), lines(xs, hx0, hx1, 4), lines(xs, hx1, x1, 3);
    lines(ys, -y1, -hy, 6), lines(ys, -hy, hy, 4), lines(ys, hy, y1, 6);
    lines(zs, z0, z1, 5);
    auto in_hole = [=](double x, double y, double) { return within(x, hx0, hx1) && within(y, -hy, hy); };
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [&](double x, double y, double z) { return !in_hole(x, y, z); },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    skin(m, blk, 2, [](double, double, double) { return true; });
    return m;
}

// ---------------------------------------------------------------------------------------
// Sled barrier (test 16, decks/sled/): a foam block on its backing plate, in the plate body's
// frame: origin at the centre of the plate's front face, the block from y = -depth (its struck
// face, normal -y, towards the dummy's left side) back to y = 0 (on the plate), x across the
// dummy's front-to-back, z up. Cells nx x ny x nz (cubes of 25 mm). Part 1 the foam (HEXA8). Node set Back_nod: the face on the plate (supported).
// Dimensions and reasons: docs/dotsid.md, the sled section.
// ---------------------------------------------------------------------------------------
Mesh sled_foam_block(double width, double height, double depth, int nx, int ny, int nz) {
    std::vector<double> xs, ys, zs;
    lines(xs, -0.5 * width, 0.5 * width, nx), lines(ys, -depth, 0.0, ny), lines(zs, -0.5 * height, 0.5 * height, nz);
    Mesh m;
    const Block blk = hex_block(m, xs, ys, zs, 1, [](double, double, double) { return true; },
                                [](double x, double y, double z) { return P3{x, y, z}; });
    m.node_sets.push_back({"Back_nod", block_nodes(blk, [](double, double y, double) { return near(y, 0.0); })});
    return m;
}

void write_sled_meshes(const std::filesystem::path& out) {
    // 25 mm cells: the faces 300 mm across (x), the thorax block 350 mm high, the abdomen 75, the pelvis 225
    write(out / "sled/mesh/foam_block_300x350x100.xml",
          "Sled barrier thorax foam block, 300 x 350 mm face, 100 mm deep (part 1, HEXA8), backing plate frame, struck face normal -y.",
          sled_foam_block(0.300, 0.350, 0.100, 12, 4, 14));
    write(out / "sled/mesh/foam_block_300x75x100.xml",
          "Sled barrier abdomen foam block, 300 x 75 mm face, 100 mm deep (part 1, HEXA8), backing plate frame, struck face normal -y.",
          sled_foam_block(0.300, 0.075, 0.100, 12, 4, 3));
    write(out / "sled/mesh/foam_block_300x225x100.xml",
          "Sled barrier pelvis foam block, 300 x 225 mm face, 100 mm deep (part 1, HEXA8), backing plate frame, struck face normal -y.",
          sled_foam_block(0.300, 0.225, 0.100, 12, 4, 9));
}

// ---------------------------------------------------------------------------------------
// NULL geometry of the rigid parts (docs/dotsid.md section 9.7): closed quadrilateral surfaces
// (MEM4, MATERIAL.NULL in decks/dotsid/dotsid_null_geometry.xml), each in its body's frame, every
// node supported on the body: zero mass, they move with it. Each is a rounded box: the box of
// half-extents h + r about a centre with its edges and corners rounded by radii r (per axis: an
// elliptical rounding; h = 0 on two axes makes a cylinder, on all three an ellipsoid), meshed as the
// surface grid of that box mapped onto it: flat faces in cells of about `cell`, each rounding band
// split equiangularly on its quarter arc (the cube-sphere's mapping, whose corner cells meet at
// 120 degrees: scaled Jacobian 0.87 on a sphere).
// ---------------------------------------------------------------------------------------

// The grid lines of one axis: the rounding band below -h, the flat part [-h, h], the band above h
// (as offsets from the centre, in the box's coordinate: h + r tan(angle) in a band).
std::vector<double> rounded_lines(double h, double r, double cell) {
    const double kQuarter = std::atan(1.0);   // the band's 45 degrees of arc on each face
    const int band = std::max(1, static_cast<int>(std::lround(r * kQuarter / cell)));
    const int flat = h > 0 ? std::max(1, static_cast<int>(std::lround(2 * h / cell))) : 0;
    std::vector<double> v;
    for (int i = band; i >= 1; --i) v.push_back(-h - r * std::tan(kQuarter * i / band));
    if (flat == 0) v.push_back(0.0);
    for (int i = 0; flat > 0 && i <= flat; ++i) v.push_back(-h + 2 * h * i / flat);
    for (int i = 1; i <= band; ++i) v.push_back(h + r * std::tan(kQuarter * i / band));
    return v;
}

// The closed surface of the box with grid lines xs, ys, zs: its six faces' cells as
// quadrilaterals ordered outward, part `part`, each grid node on it mapped by `map`. Nodes in
// grid order (z slowest).
void box_surface(Mesh& m, const std::vector<double>& xs, const std::vector<double>& ys, const std::vector<double>& zs,
                 int part, const std::function<P3(double, double, double)>& map) {
    const std::array<int, 3> n{static_cast<int>(xs.size()), static_cast<int>(ys.size()), static_cast<int>(zs.size())};
    std::vector<int> index(static_cast<size_t>(n[0] * n[1] * n[2]), -1);
    auto grid = [&](const std::array<int, 3>& g) { return static_cast<size_t>(g[0] + n[0] * (g[1] + n[1] * g[2])); };
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                if (i > 0 && i + 1 < n[0] && j > 0 && j + 1 < n[1] && k > 0 && k + 1 < n[2]) continue;   // inside
                index[grid({i, j, k})] = static_cast<int>(m.nodes.size());
                m.nodes.push_back(map(xs[static_cast<size_t>(i)], ys[static_cast<size_t>(j)], zs[static_cast<size_t>(k)]));
            }
    // Face normal to axis a at its low or high end; its cells in the axes a1 = a + 1, a2 = a + 2
    // (cyclic), whose cross product is +a: counter-clockwise seen from outside at the high end,
    // reversed at the low end.
    for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
            const int a1 = (a + 1) % 3, a2 = (a + 2) % 3;
            for (int p = 0; p + 1 < n[a1]; ++p)
                for (int q = 0; q + 1 < n[a2]; ++q) {
                    auto node = [&](int pp, int qq) {
                        std::array<int, 3> g{};
                        g[a] = side ? n[a] - 1 : 0, g[a1] = pp, g[a2] = qq;
                        return index[grid(g)];
                    };
                    std::array<int, 4> quad{node(p, q), node(p + 1, q), node(p + 1, q + 1), node(p, q + 1)};
                    if (!side) std::swap(quad[1], quad[3]);
                    m.quad.push_back(quad);
                    m.quad_part.push_back(part);
                }
        }
}

// A rounded box's surface (part 1) about centre c with flat half-extents h and rounding radii r,
// cells of about `cell`; node set `nodes` (all of them: the support).
Mesh rounded_box(P3 c, P3 h, P3 r, double cell, const std::string& nodes) {
    Mesh m;
    const std::vector<double> xs = rounded_lines(h.x, r.x, cell), ys = rounded_lines(h.y, r.y, cell),
                              zs = rounded_lines(h.z, r.z, cell);
    box_surface(m, xs, ys, zs, 1, [=](double u, double v, double w) {
        // the nearest point of the flat box, and the way out of it in radii
        const double ku = std::clamp(u, -h.x, h.x), kv = std::clamp(v, -h.y, h.y), kw = std::clamp(w, -h.z, h.z);
        const double du = (u - ku) / r.x, dv = (v - kv) / r.y, dw = (w - kw) / r.z;
        const double d = std::sqrt(du * du + dv * dv + dw * dw);   // > 0: the grid is on the outer box
        return P3{c.x + ku + r.x * du / d, c.y + kv + r.y * dv / d, c.z + kw + r.z * dw / d};
    });
    std::vector<int> all(m.nodes.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    m.node_sets.push_back({nodes, all});
    return m;
}

// Each rigid part's shape: dimensions and their reasons in docs/dotsid.md section 9.7 (body frames
// of section 1; the seated 50th percentile male of section 3). A shape symmetric about its body's
// x-z plane serves both sides (the legs).
void write_null_geometry(const std::filesystem::path& out) {
    const std::string frame = " frame: NULL geometry (part 1, QUAD4 MEM4), every node supported (node set ";
    auto put = [&](const char* file, const std::string& what, const std::string& nodes, const Mesh& m) {
        write(out / "dotsid/mesh" / file, what + frame + nodes + ").", m);
    };
    // head: an ellipsoid 200 x 155 x 240 mm about the occipital pin's frame, its top the vertex
    // (0.155 above the pin), centred 12 mm ahead of the pin (the head's CoG x)
    put("null_head.xml", "DoTSID head, Head_bod", "HeadNull_nod",
        rounded_box({0.012, 0, 0.035}, {0, 0, 0}, {0.100, 0.0775, 0.120}, 0.025, "HeadNull_nod"));
    // neck: a cylinder of radius 40 mm from the neck bracket to the occipital pin (0.1212), its
    // end edges rounded 10 mm
    put("null_neck.xml", "DoTSID neck, Neck_bod", "NeckNull_nod",
        rounded_box({0, 0, 0.0606}, {0, 0, 0.0506}, {0.040, 0.040, 0.010}, 0.015, "NeckNull_nod"));
    // lumbar column: two cylinders of radius 38 mm (the abdominal insert's hole surfaces'), each
    // one lumbar body's 64.3 mm, ends rounded 8 mm
    put("null_lumbar_low.xml", "DoTSID lumbar spine, lower half, Lumbar_low_bod", "LumbarNull_nod",
        rounded_box({-0.0012, 0, 0.03215}, {0, 0, 0.02415}, {0.038, 0.038, 0.008}, 0.015, "LumbarNull_nod"));
    put("null_lumbar_up.xml", "DoTSID lumbar spine, upper half, Lumbar_up_bod", "LumbarNull_nod",
        rounded_box({0.0012, 0, 0.03215}, {0, 0, 0.02415}, {0.038, 0.038, 0.008}, 0.015, "LumbarNull_nod"));
    // thoracic spine box: 90 mm front to back (x -0.075 .. 0.015, about the T1 and T12 sensors'
    // x = -0.030), 80 mm wide (the damper mount on its side at y = 0.040), from the thorax-lumbar
    // adaptor (z = 0) to 10 mm under the neck bracket (0.3205); edges rounded 15 mm
    put("null_thoracic_spine.xml", "DoTSID thoracic spine box, Thorax_bod", "SpineBoxNull_nod",
        rounded_box({-0.030, 0, 0.15525}, {0.030, 0.025, 0.14025}, {0.015, 0.015, 0.015}, 0.015, "SpineBoxNull_nod"));
    // upper leg bone: a round bar of radius 20 mm along the femur's x from the hip ball (20 mm
    // behind the hip centre) to the post-knee hinge (0.367), hemispherical ends
    put("null_femur.xml", "DoTSID upper leg bone (left and right), Femur_L_bod / Femur_R_bod", "FemurNull_nod",
        rounded_box({0.1735, 0, 0}, {0.1735, 0, 0}, {0.020, 0.020, 0.020}, 0.020, "FemurNull_nod"));
    // knee (post knee and knee cap): 120 x 100 x 110 mm from 10 mm behind the post-knee hinge to
    // 45 mm ahead of the knee pivot (0.065), about the post knee's CoG; edges rounded 20 mm
    put("null_knee.xml", "DoTSID knee (post knee and knee cap, left and right), PostKnee_L_bod / PostKnee_R_bod",
        "KneeNull_nod", rounded_box({0.050, 0, 0.005}, {0.040, 0.030, 0.035}, {0.020, 0.020, 0.020}, 0.020, "KneeNull_nod"));
    // lower leg: an elliptical cylinder 100 mm deep (x) and 90 mm wide from the knee pivot down to
    // 17 mm above the ankle pivot (z 0 .. -0.400), about the tibia's CoG x; ends rounded 30 mm
    put("null_lower_leg.xml", "DoTSID lower leg (left and right), Tibia_L_bod / Tibia_R_bod", "LowerLegNull_nod",
        rounded_box({0.010, 0, -0.200}, {0, 0, 0.170}, {0.050, 0.045, 0.030}, 0.025, "LowerLegNull_nod"));
    // foot: 260 x 100 x 80 mm, from 60 mm behind the ankle pivot to the toes, the sole 80 mm below
    // the pivot (the heel 0.41 m under the seat, section 3); edges rounded 20 mm
    put("null_foot.xml", "DoTSID foot (left and right), Foot_L_bod / Foot_R_bod", "FootNull_nod",
        rounded_box({0.070, 0, -0.040}, {0.110, 0.030, 0.020}, {0.020, 0.020, 0.020}, 0.020, "FootNull_nod"));
    // damper cylinder: radius 20 mm, 70 mm along y from its mount (the body's inertia, section
    // 2.3); rod end and clevis: radius 8 mm, 70 mm from the clevis pin back into the cylinder
    put("null_damper.xml", "DoTSID damper cylinder, Damper_bod", "DamperNull_nod",
        rounded_box({0, 0.035, 0}, {0, 0.030, 0}, {0.020, 0.005, 0.020}, 0.010, "DamperNull_nod"));
    put("null_damper_rod.xml", "DoTSID damper rod end, DamperRod_bod", "DamperRodNull_nod",
        rounded_box({0, -0.035, 0}, {0, 0.031, 0}, {0.008, 0.004, 0.008}, 0.006, "DamperRodNull_nod"));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: dotsid_mesh OUTDIR   (writes OUTDIR/dotsid/mesh, OUTDIR/lgi/mesh, OUTDIR/sled/mesh and OUTDIR/vehicle/mesh *.xml)\n");
        return 2;
    }
    const std::filesystem::path out = argv[1];
    try {
        write(out / "dotsid/mesh/pelvis.xml", "DoTSID pelvis flesh (part 1, HEXA8) and outside skin (part 2, QUAD4), Pelvis_bod frame.", pelvis());
        write(out / "dotsid/mesh/rib_pads.xml", "DoTSID left rib pads (part 1, HEXA8), Ribs_L_bod frame.", rib_pads());
        write(out / "dotsid/mesh/arm_foam_l.xml", "DoTSID left arm foam (part 1, HEXA8), Thorax_bod frame.", arm_foam());
        write(out / "lgi/mesh/plate_150x150.xml", "LGI impactor plate face, 150 x 150 mm (part 1, QUAD4), plate body frame, normal -y.",
              lgi_plate(0.150, 0.150, 6, 6));
        write(out / "lgi/mesh/plate_150x80.xml", "LGI impactor plate face, 150 x 80 mm (part 1, QUAD4), plate body frame, normal -y.",
              lgi_plate(0.150, 0.080, 6, 4));
        write(out / "dotsid/mesh/abdomen.xml", "DoTSID abdominal insert: foam (part 1, HEXA8) and skin (part 2, QUAD4), Pelvis_bod frame.",
              abdomen());
        write(out / "vehicle/mesh/door_trim.xml", "Vehicle door trim (part 1, HEXA8), door body frame (the seat frame at the start).",
              door_trim());
        write(out / "vehicle/mesh/armrest_face.xml",
              "Vehicle armrest face (part 1, QUAD4), armrest body frame (the seat frame at the start), normal -y.", armrest_face());
        write_sled_meshes(out);
        write_null_geometry(out);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dotsid_mesh: %s\n", e.what());
        return 1;
    }
    return 0;
}
