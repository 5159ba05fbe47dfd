#pragma once
// FE-FE contact search: which slave nodes may touch which master segments (broad phase), and
// where a node lies against one segment (narrow phase).
//
// The scheme is node to segment (Hallquist, Goudreau & Benson 1985, "Sliding interfaces with
// contact-impact in large-scale Lagrangian computations", CMAME 51; Wriggers, "Computational
// Contact Mechanics", 2nd ed. 2006, ch. 4 and 9): every slave node is projected onto the
// master segments near it; a projection inside a segment with a negative gap is a penetration,
// and the reaction is spread on the segment's nodes with the shape-function weights of the
// projection.
//
// The broad phase is a bucket search (Benson & Hallquist 1990, "A single surface contact
// algorithm for the post-buckling analysis of shell structures", CMAME 78): a uniform grid,
// here hashed (Teschner et al. 2003, "Optimized spatial hashing for collision detection of
// deformable objects", VMV), rebuilt only when the nodes have moved far enough to invalidate
// it (the Verlet neighbour list criterion, Verlet 1967; Allen & Tildesley, "Computer
// Simulation of Liquids", sec. 5.3). search.cpp gives the details and the costs.
//
//   SurfaceMesh m{segs, {}}; fill_nodes(m);
//   BucketSearch bs; bs.init(m, slave_nodes, false, {}, x);
//   every cycle: bs.update(x); for each k: for (int s : bs.candidates(k)) node_segment(x, m.segments[s], p_k);
//
// No function here allocates after init except as BucketSearch::update says.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/model/function.hpp"   // Vec3

namespace occ::solver::contact {

using Segment = std::array<std::int32_t, 4>;

// A triangle: nodes[3] == -1, or nodes[3] == nodes[2] (a degenerate quadrilateral, as decks
// write triangles in four-node records).
inline bool is_triangle(const Segment& s) { return s[3] < 0 || s[3] == s[2]; }

// ---- narrow phase -----------------------------------------------------------------------------

struct SegmentHit {
    bool inside = false;     // the projection lies within the segment, up to edge_tol (node_segment)
    double gap = 0;          // n.(p - point): > 0 in front of the segment (outside), < 0 penetrating
    Vec3 normal = Vec3::Zero();   // unit outward normal of the segment at `point`
    Vec3 point = Vec3::Zero();    // the projection (on the segment: sum_i w_i x_i)
    std::array<double, 4> w{};    // shape-function weights of `point` on the segment's nodes (sum 1; w[3] = 0 for triangles)
    std::array<double, 2> s{};    // local coordinates: (xi, eta) in [-1, 1]^2 for a quad, (w1, w2) for a triangle
};

// A node at p against the segment seg of the nodes at x (x[3 i .. 3 i + 2] the node i).
// The outward normal follows the node order by the right-hand rule.
// - Triangle: the exact projection onto its plane, n = (x1 - x0) x (x2 - x0) / |..|, with its
//   barycentric weights; inside when every weight is >= -edge_tol.
// - Quadrilateral: the bilinear surface x(xi, eta) = sum_a N_a x_a, N_a = (1 + xi xi_a)(1 + eta
//   eta_a) / 4 (warped in general). The closest point solves (x - p).x_xi = (x - p).x_eta = 0,
//   by Newton from the centre (the exact Hessian, whose only second derivative is the warp
//   x_xi_eta = (x0 - x1 + x2 - x3) / 4; Gauss-Newton where it is not positive definite), to
//   |step| < 1e-13, at most 12 steps; inside when |xi|, |eta| <= 1 + edge_tol. n = x_xi x
//   x_eta / |..| there, which is (x2 - x0) x (x3 - x1) normalised at the centre and, at a
//   stationary point, parallel to p - point: gap = +-|p - point|.
// edge_tol is in the segment's own coordinates (a fraction of its size): it closes the seam
// between two neighbouring segments against round-off.
// When the projection is not inside, the fields describe the nearest point of the segment's
// boundary (the closest of the closest points on its straight edges): exact for a triangle
// and for a flat quad; for a warped quad it assumes the surface has no second, interior local
// minimum of the distance (true for warps and distances small against the segment's size).
// There gap is the normal component n.(p - point) only; normal = n at that boundary point.
// A degenerate segment (zero area) gives inside = false and a zero normal.
SegmentHit node_segment(const double* x, const Segment& seg, const Vec3& p, double edge_tol = 1e-6);

// The closest points of two straight edges, P = p0 + s (p1 - p0) and Q = q0 + t (q1 - q0), of
// the lines through them (s, t unbounded: the caller decides whether they lie on the edges).
// parallel: the edges are parallel to 1e-10 of their lengths' product (no single pair).
struct EdgeHit {
    bool parallel = true;
    double s = 0, t = 0;
    Vec3 P = Vec3::Zero(), Q = Vec3::Zero();
};
EdgeHit edge_edge(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// ---- broad phase ------------------------------------------------------------------------------

struct SurfaceMesh {                 // a contact surface: its segments and its nodes
    std::vector<Segment> segments;
    std::vector<std::int32_t> nodes;   // the distinct nodes of the segments (sorted)
};
// nodes = the sorted distinct nodes of segments.
void fill_nodes(SurfaceMesh& m);

// Lengths in the model's units; 0 (or less): chosen at init from L, the mean over the master
// segments of the longest edge of their bounding boxes:
//   depth = L / 2   capture distance: a segment's box is inflated by depth, so every node
//                   within depth of the segment (in front or penetrating) is a candidate;
//                   a node that penetrates deeper than depth may be lost (set it to at least
//                   the deepest penetration expected, plus any contact thickness);
//   margin = L / 4  Verlet skin: the boxes are further inflated by margin, and the list is
//                   rebuilt only when the nodes' displacements since the last build add up
//                   to more than it (update);
//   cell = L + 2 (depth + margin) = 2.5 L   the grid's cell, the width of an inflated box of
//                   the mean size: such a box covers at most 2 cells per axis.
// depth and margin follow the segment size, not the cell, so that setting the cell changes
// only the cost, never what is found (bench/bench_search.cpp, two sheets: cells of 2 to 4 L
// build equally fast, within 10 %; 1 to 1.5 L 20 to 25 % slower with twice the memory;
// larger cells put more segments in a node's cell where the surface is folded: 2.5 L).
// reach: added to the depth (and twice to the cell) after the automatic values are chosen: a
// contact's thickness, or half the longest slave edge when the slave points are edge midpoints.
struct SearchParams {
    double margin = 0;
    double cell = 0;
    double depth = 0;
    double reach = 0;
};

class BucketSearch {
public:
    // master: the segments (copied; master.nodes is recomputed, not trusted); slave_nodes: the
    // node indices to test (copied). self: the slave nodes are the master surface's own (self
    // contact): a node is then never paired with a segment it belongs to. x: the positions.
    // xs: where the slave points are, when they are not nodes of x (the midpoints of edges for
    // edge-to-edge contact: slave_nodes then index xs); null: x. Builds the candidate list once.
    void init(const SurfaceMesh& master, std::span<const std::int32_t> slave_nodes, bool self, SearchParams p,
              const double* x, const double* xs = nullptr);

    // Every FE cycle, with the current positions. With d_s and d_m the largest displacements
    // (max-norm, |dx|_inf) of a slave and of a master node since the last build, rebuilds when
    //   d_s + d_m > margin,
    // and returns true; else returns false at once, after that O(n) check. Until then every
    // pair (k, segment) with the slave node inside the segment's current box inflated by depth
    // is still a candidate: the box has moved by at most d_m per axis, the node by at most
    // d_s, and the candidates were every node inside the box inflated by depth + margin.
    // (In self contact, where d_s = d_m, this is "some node moved more than margin / 2";
    // otherwise it never rebuilds more often than that rule, and a still master lets the
    // slave nodes travel the whole margin.)
    // Allocation: none while the candidate count and the grid's entry count stay below what
    // the vectors already hold (they keep their capacity, with 25 % slack from the first build);
    // a deformation that adds candidates may grow them the first few times.
    bool update(const double* x, const double* xs = nullptr);

    // Rebuilds now, whatever the displacements (update calls it; also for benchmarks).
    void rebuild(const double* x, const double* xs = nullptr);

    // The candidate segments (indices into master.segments) of slave node k (index into
    // slave_nodes): exactly those whose box inflated by depth + margin held the node at the
    // last build (less its own segments in self contact). Ascending, except that segments
    // too big to bin (search.cpp) come after the others.
    std::span<const std::int32_t> candidates(int k) const {
        return {cand_.data() + first_[k], static_cast<std::size_t>(first_[k + 1] - first_[k])};
    }
    std::size_t candidate_count() const { return cand_.size(); }
    std::size_t grid_entries() const { return entry_.size(); }   // (cell, segment) entries of the last build

    int rebuilds() const { return rebuilds_; }                 // builds so far, the one of init included
    const SearchParams& params() const { return params_; }     // as used (the automatic values filled in)
    double segment_size() const { return size_; }              // L
    int slave_count() const { return static_cast<int>(slave_.size()); }
    int segment_count() const { return static_cast<int>(seg_.size()); }
    std::size_t memory_bytes() const;                          // held by the vectors (capacity)

private:
    void bin(const double* x, const double* xs);

    std::vector<Segment> seg_;
    std::vector<std::int32_t> master_nodes_, slave_;
    bool self_ = false;
    SearchParams params_;
    double size_ = 0;
    int rebuilds_ = 0;
    // positions at the last build (gathered: 3 per node of slave_, of master_nodes_)
    std::vector<double> xs_ref_, xm_ref_;
    // the grid, per build: each segment's box inflated by depth + margin (lo xyz, hi xyz);
    // bucket b's segments are entry_[start_[b] .. start_[b + 1]); big_: the segments covering
    // too many cells to bin (search.cpp)
    std::vector<std::array<double, 6>> box_;
    std::vector<std::int32_t> start_, entry_, big_;
    std::uint64_t mask_ = 0;          // buckets - 1 (a power of two less one)
    double origin_[3] = {0, 0, 0};
    std::uint64_t stride_[2] = {1, 1};
    // candidates: slave k's are cand_[first_[k] .. first_[k + 1])
    std::vector<std::int32_t> first_, cand_;
};

}  // namespace occ::solver::contact
