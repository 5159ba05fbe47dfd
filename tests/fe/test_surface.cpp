// Contact surfaces of FE meshes (fe::surface_segments): the free faces of a solid mesh, each
// once and oriented outward, and none of the faces between two solids.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "solver/fe/mesh_tools.hpp"

using namespace occ::solver;
using namespace occ::solver::fe;

namespace {

Vec3 X(const std::vector<double>& x, std::int32_t n) { return Vec3(x[3 * n], x[3 * n + 1], x[3 * n + 2]); }

// Every segment's normal (right-hand rule) points away from the box's centre, and the
// segments' vector areas sum to zero (a closed surface) and their areas to the box's.
void expect_closed_outward(const std::vector<SurfaceSegment>& segs, const std::vector<double>& x, const Vec3& centre,
                           double area) {
    Vec3 sum = Vec3::Zero();
    double total = 0;
    for (const SurfaceSegment& s : segs) {
        const bool tri = s.nodes[3] < 0;
        const Vec3 a = tri ? Vec3(0.5 * (X(x, s.nodes[1]) - X(x, s.nodes[0])).cross(X(x, s.nodes[2]) - X(x, s.nodes[0])))
                           : Vec3(0.5 * (X(x, s.nodes[2]) - X(x, s.nodes[0])).cross(X(x, s.nodes[3]) - X(x, s.nodes[1])));
        Vec3 c = Vec3::Zero();
        const int k = tri ? 3 : 4;
        for (int i = 0; i < k; ++i) c += X(x, s.nodes[static_cast<size_t>(i)]) / k;
        EXPECT_GT(a.dot(c - centre), 0) << "segment of element " << s.element << " points inward";
        sum += a;
        total += a.norm();
    }
    EXPECT_LT(sum.norm(), 1e-12 * total) << "the surface is not closed";
    EXPECT_NEAR(total, area, 1e-12 * area);
}

}  // namespace

TEST(SurfaceSegments, FreeFacesOfAHexahedralBoxAreOutwardAndClosed) {
    const BoxMesh m = box_mesh(3, 2, 2, {0.3, 0.2, 0.1}, {1, 2, 3});
    const FeModel fe = single_block_model(m.x, m.hexa, Formulation::Solid8Reduced, Material{}, Property{});
    std::vector<std::int32_t> all(static_cast<size_t>(m.node_count()));
    std::iota(all.begin(), all.end(), 0);
    const std::vector<SurfaceSegment> segs = surface_segments(fe, 0, all);
    EXPECT_EQ(segs.size(), 2u * (3 * 2 + 3 * 2 + 2 * 2));   // the six faces of the box, no inner one
    expect_closed_outward(segs, m.x, Vec3(1.15, 2.1, 3.05), 2 * (0.3 * 0.2 + 0.3 * 0.1 + 0.2 * 0.1));
    // a node set of one corner element's nodes: only the faces all of whose nodes are in it
    std::vector<std::int32_t> corner(m.hexa.begin(), m.hexa.begin() + 8);
    std::sort(corner.begin(), corner.end());
    EXPECT_EQ(surface_segments(fe, 0, corner).size(), 3u);   // its three faces on the box's surface
}

TEST(SurfaceSegments, FreeFacesOfATetrahedralSplitAreOutwardAndClosed) {
    const BoxMesh m = box_mesh(2, 2, 1, {0.2, 0.2, 0.1});
    const std::vector<std::int32_t> tets = hexa_to_tetra(m.hexa, m.x);
    const FeModel fe = single_block_model(m.x, tets, Formulation::Tetra4, Material{}, Property{});
    std::vector<std::int32_t> all(static_cast<size_t>(m.node_count()));
    std::iota(all.begin(), all.end(), 0);
    const std::vector<SurfaceSegment> segs = surface_segments(fe, 0, all);
    EXPECT_EQ(segs.size(), 2u * 2 * (2 * 2 + 2 * 1 + 2 * 1));   // each square face split in two triangles
    for (const SurfaceSegment& s : segs) EXPECT_LT(s.nodes[3], 0);
    expect_closed_outward(segs, m.x, Vec3(0.1, 0.1, 0.05), 2 * (0.04 + 0.02 + 0.02));
}

// A skin of shells on a foam's top face: a group of the foam alone has the foam's faces (the
// skin is another part's); with the skin, the top is the skin's shells, counted once.
TEST(SurfaceSegments, ASkinOnASolidIsCountedOnceAndOnlyInItsGroup) {
    const BoxMesh m = box_mesh(2, 2, 1, {0.2, 0.2, 0.1});
    FeModel fe = single_block_model(m.x, m.hexa, Formulation::Solid8Reduced, Material{}, Property{});
    ElementBlock skin;
    skin.formulation = Formulation::Shell4;
    skin.part = 0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            for (const int n : {m.node(i, j, 1), m.node(i + 1, j, 1), m.node(i + 1, j + 1, 1), m.node(i, j + 1, 1)})
                skin.nodes.push_back(n);
    skin.count = 4;
    fe.blocks.push_back(skin);
    std::vector<std::int32_t> all(static_cast<size_t>(m.node_count()));
    std::iota(all.begin(), all.end(), 0);
    std::vector<std::pair<int, int>> foam, both;
    for (int e = 0; e < 4; ++e) foam.emplace_back(0, e);
    both = foam;
    for (int e = 0; e < 4; ++e) both.emplace_back(1, e);
    const std::vector<SurfaceSegment> a = surface_segments(fe, 0, all, &foam);
    const std::vector<SurfaceSegment> b = surface_segments(fe, 0, all, &both);
    const size_t faces = 2 * (2 * 2 + 2 * 1 + 2 * 1);
    EXPECT_EQ(a.size(), faces);
    EXPECT_EQ(b.size(), faces);
    EXPECT_EQ(std::count_if(a.begin(), a.end(), [](const SurfaceSegment& s) { return s.block == 1; }), 0);
    EXPECT_EQ(std::count_if(b.begin(), b.end(), [](const SurfaceSegment& s) { return s.block == 1; }), 4);
}
