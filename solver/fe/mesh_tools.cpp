#include "solver/fe/mesh_tools.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "solver/fe/elements.hpp"
#include "solver/fe/fe.hpp"

namespace occ::solver::fe {

BoxMesh box_mesh(int nx, int ny, int nz, const std::array<double, 3>& length, const std::array<double, 3>& origin) {
    if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("box_mesh: at least one element per direction");
    BoxMesh m;
    m.nx = nx, m.ny = ny, m.nz = nz;
    m.x.resize(3 * static_cast<std::size_t>(m.node_count()));
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                double* p = m.x.data() + 3 * m.node(i, j, k);
                p[0] = origin[0] + length[0] * i / nx;
                p[1] = origin[1] + length[1] * j / ny;
                p[2] = origin[2] + length[2] * k / nz;
            }
    m.hexa.reserve(8 * static_cast<std::size_t>(nx) * ny * nz);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const int c[8] = {m.node(i, j, k),         m.node(i + 1, j, k),         m.node(i + 1, j + 1, k),
                                  m.node(i, j + 1, k),     m.node(i, j, k + 1),         m.node(i + 1, j, k + 1),
                                  m.node(i + 1, j + 1, k + 1), m.node(i, j + 1, k + 1)};
                m.hexa.insert(m.hexa.end(), c, c + 8);
            }
    return m;
}

std::vector<std::int32_t> hexa_to_tetra(const std::vector<std::int32_t>& hexa, const std::vector<double>& x) {
    // Kuhn simplices of the unit cube: from corner (0,0,0) (node 1) to (1,1,1) (node 7) along
    // the edges in the six orders of x, y, z (0-based HEXA8 nodes).
    static constexpr int kTet[6][4] = {{0, 1, 2, 6}, {0, 1, 5, 6}, {0, 3, 2, 6},
                                       {0, 3, 7, 6}, {0, 4, 5, 6}, {0, 4, 7, 6}};
    std::vector<std::int32_t> out;
    out.reserve(hexa.size() / 8 * 24);
    for (std::size_t e = 0; e + 8 <= hexa.size(); e += 8)
        for (const auto& t : kTet) {
            std::int32_t n[4] = {hexa[e + t[0]], hexa[e + t[1]], hexa[e + t[2]], hexa[e + t[3]]};
            auto p = [&](int k, int i) {
                return x[3 * static_cast<std::size_t>(n[k]) + i] - x[3 * static_cast<std::size_t>(n[0]) + i];
            };
            const double a[3] = {p(1, 0), p(1, 1), p(1, 2)}, b[3] = {p(2, 0), p(2, 1), p(2, 2)},
                         c[3] = {p(3, 0), p(3, 1), p(3, 2)};
            const double v6 = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                              a[2] * (b[0] * c[1] - b[1] * c[0]);
            if (v6 < 0) std::swap(n[1], n[2]);   // the odd orders of the edges
            out.insert(out.end(), n, n + 4);
        }
    return out;
}

namespace {

// Faces of the solids in element-local node numbers, outward by the right-hand rule (HEXA8:
// nodes 1-4 the bottom face counter-clockwise seen from +z, 5-8 above them; TETRA4: 1-2-3
// counter-clockwise seen from node 4).
constexpr int kHexaFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr int kTetraFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

bool is_solid(Formulation f) {
    return f == Formulation::Solid8Reduced || f == Formulation::Solid8Full || f == Formulation::Tetra4;
}
bool is_sheet(Formulation f) {
    return f == Formulation::Shell3 || f == Formulation::Shell4 || f == Formulation::Membrane3 || f == Formulation::Membrane4;
}

// A face with repeated nodes (degenerate hexahedra) keeps its distinct nodes in order.
std::array<std::int32_t, 4> distinct_face(const std::int32_t* n, int count) {
    std::array<std::int32_t, 4> f{-1, -1, -1, -1};
    int k = 0;
    for (int i = 0; i < count; ++i)
        if (k == 0 || (n[i] != f[static_cast<std::size_t>(k - 1)] && !(i == count - 1 && n[i] == f[0])))
            f[static_cast<std::size_t>(k++)] = n[i];
    if (k < 3) f[0] = -1;   // no area
    return f;
}

}  // namespace

std::vector<SurfaceSegment> surface_segments(const FeModel& fe, int fe_model, const std::vector<std::int32_t>& nodes,
                                             const std::vector<std::pair<int, int>>* elements) {
    auto nodes_in = [&](const std::array<std::int32_t, 4>& f) {
        for (const std::int32_t n : f)
            if (n >= 0 && !std::binary_search(nodes.begin(), nodes.end(), n)) return false;
        return true;
    };
    auto in_set = [&](const SurfaceSegment& s) {
        return elements ? std::binary_search(elements->begin(), elements->end(), std::make_pair(s.block, s.element))
                        : nodes_in(s.nodes);
    };
    auto sorted = [](std::array<std::int32_t, 4> k) {
        std::sort(k.begin(), k.end());
        return k;
    };
    std::vector<SurfaceSegment> out;
    // Solid faces keyed by their sorted nodes: a face met twice is between two solids.
    std::map<std::array<std::int32_t, 4>, std::pair<int, SurfaceSegment>> faces;
    for (std::size_t b = 0; b < fe.blocks.size(); ++b) {
        const ElementBlock& B = fe.blocks[b];
        if (fe.parts[static_cast<std::size_t>(B.part)].fe_model != fe_model) continue;
        const int nn = nodes_per_element(B.formulation);
        for (int e = 0; e < B.count; ++e) {
            const std::int32_t* en = B.nodes.data() + static_cast<std::size_t>(e) * static_cast<std::size_t>(nn);
            auto add_face = [&](const std::array<std::int32_t, 4>& f) {
                if (f[0] < 0) return;
                auto [it, fresh] = faces.try_emplace(sorted(f), 0, SurfaceSegment{f, static_cast<int>(b), e});
                ++it->second.first;
                (void)fresh;
            };
            if (is_sheet(B.formulation)) {
                SurfaceSegment s{distinct_face(en, nn), static_cast<int>(b), e};
                if (s.nodes[0] >= 0 && in_set(s)) out.push_back(s);
            } else if (B.formulation == Formulation::Tetra4) {
                for (const auto& lf : kTetraFaces) {
                    const std::int32_t f[3] = {en[lf[0]], en[lf[1]], en[lf[2]]};
                    add_face(distinct_face(f, 3));
                }
            } else if (is_solid(B.formulation)) {
                for (const auto& lf : kHexaFaces) {
                    const std::int32_t f[4] = {en[lf[0]], en[lf[1]], en[lf[2]], en[lf[3]]};
                    add_face(distinct_face(f, 4));
                }
            }
        }
    }
    std::vector<std::array<std::int32_t, 4>> sheets;   // the accepted shells' keys
    for (const SurfaceSegment& s : out) sheets.push_back(sorted(s.nodes));
    std::sort(sheets.begin(), sheets.end());
    std::vector<SurfaceSegment> free;
    for (const auto& [key, v] : faces)
        if (v.first == 1 && in_set(v.second) && !std::binary_search(sheets.begin(), sheets.end(), key))
            free.push_back(v.second);
    // element order (deterministic, and neighbours stay near each other in memory)
    std::sort(free.begin(), free.end(), [](const SurfaceSegment& a, const SurfaceSegment& b) {
        return a.block != b.block ? a.block < b.block : a.element < b.element;
    });
    out.insert(out.end(), free.begin(), free.end());
    return out;
}

FeModel single_block_model(const std::vector<double>& x, const std::vector<std::int32_t>& connectivity,
                           Formulation formulation, const Material& material, const Property& property,
                           const std::vector<FunctionXY>& functions) {
    FeModel fe;
    const int n = static_cast<int>(x.size() / 3);
    FeModelInfo info;
    info.name = "FE_MODEL";
    fe.models.push_back(info);
    fe.node_ids.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) fe.node_ids[static_cast<std::size_t>(i)] = i + 1;
    fe.node_model.assign(static_cast<std::size_t>(n), 0);
    fe.x0 = x;
    fe.node_supported.assign(static_cast<std::size_t>(n), 0);
    fe.materials.push_back(material);
    fe.properties.push_back(property);
    Part part;
    part.name = "part";
    part.id = 1;
    part.material = 0;
    part.property = 0;
    part.rigid = material.rigid;
    fe.parts.push_back(part);
    ElementBlock block;
    block.formulation = formulation;
    block.part = 0;
    const int nn = nodes_per_element(formulation);
    block.count = static_cast<int>(connectivity.size()) / nn;
    block.nodes = connectivity;
    block.ids.resize(static_cast<std::size_t>(block.count));
    block.rows.assign(static_cast<std::size_t>(block.count), 0);
    for (int e = 0; e < block.count; ++e) block.ids[static_cast<std::size_t>(e)] = e + 1;
    fe.blocks.push_back(std::move(block));
    compute_lumped_mass(fe, functions);
    return fe;
}

}  // namespace occ::solver::fe
