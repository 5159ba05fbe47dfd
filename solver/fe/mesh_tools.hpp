#pragma once
// Meshes for tests, benchmarks and generated decks: a structured box of hexahedra, its split
// into tetrahedra, and a one-block FeModel around a mesh (nodes, one part, one material, one
// property, lumped mass).
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "solver/fe/fe_model.hpp"

namespace occ::solver::fe {

struct BoxMesh {
    int nx = 0, ny = 0, nz = 0;
    std::vector<double> x;             // 3 per node; node (i, j, k) is node(i, j, k)
    std::vector<std::int32_t> hexa;    // 8 per element (node indices), element (i, j, k) at i + nx (j + ny k)
    int node(int i, int j, int k) const { return i + (nx + 1) * (j + (ny + 1) * k); }
    int node_count() const { return (nx + 1) * (ny + 1) * (nz + 1); }
};

// nx x ny x nz hexahedra filling [origin, origin + length]. HEXA8 node order of MADYMO /
// LS-DYNA: nodes 1-4 the bottom face (-z) counter-clockwise seen from +z, 5-8 the top face
// above them (positive volume).
BoxMesh box_mesh(int nx, int ny, int nz, const std::array<double, 3>& length,
                 const std::array<double, 3>& origin = {0, 0, 0});

// Six tetrahedra per hexahedron (Kuhn's split along the diagonal node 1 - node 7): conforming
// across the faces of a structured mesh whose hexahedra are numbered alike. Each TETRA4 is
// ordered so that nodes 1-2-3 turn counter-clockwise seen from node 4 (positive volume in x).
std::vector<std::int32_t> hexa_to_tetra(const std::vector<std::int32_t>& hexa, const std::vector<double>& x);

// A contact surface's segments (solver/contact): triangles and quadrilaterals of node indices,
// [3] = -1 for a triangle, each oriented so that the right-hand rule over its nodes gives the
// outward normal, with the block and element it came from.
struct SurfaceSegment {
    std::array<std::int32_t, 4> nodes{-1, -1, -1, -1};
    int block = -1, element = -1;
};

// The segments of FE model `fe_model`: every shell and membrane element (its node order gives
// the normal; both sides of it are surface), and every free face of its solids, a face no other
// solid of the model shares (HEXA8 faces as listed in mesh_tools.cpp, outward; a degenerate
// hexahedron's face with a repeated node is a triangle, one with two repeated nodes is
// dropped). Faces between two solids are inside the body even when only one of them is in the
// group (the group's part glued to another part). With `elements` ((block, element), sorted),
// of those elements; without, those whose nodes are all in `nodes` (sorted). A solid's face
// that a shell of the set covers (a skin on a foam) is the shell's: it is not counted twice.
std::vector<SurfaceSegment> surface_segments(const FeModel& fe, int fe_model, const std::vector<std::int32_t>& nodes,
                                             const std::vector<std::pair<int, int>>* elements = nullptr);

// A model with one FE model, one block of `formulation` over the mesh, one part, `material`
// and `property` (node and element ids 1..n), lumped mass from compute_lumped_mass.
FeModel single_block_model(const std::vector<double>& x, const std::vector<std::int32_t>& connectivity,
                           Formulation formulation, const Material& material, const Property& property,
                           const std::vector<FunctionXY>& functions = {});

}  // namespace occ::solver::fe
