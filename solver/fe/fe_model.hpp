#pragma once
// The compiled finite-element part of the Model (solver/model/model.hpp holds one FeModel
// with every FE_MODEL of the deck): nodes, element blocks, parts, properties, materials,
// supports. Immutable after compilation; indices everywhere, ids only for messages and
// output. Elements of one formulation and one part form a block processed in fixed-size
// batches (design.md "Element groups in batches").
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/fe/material.hpp"

namespace occ::solver::fe {

// Element formulations (PROPERTY.* on an element table type).
enum class Formulation : std::uint8_t {
    Truss,          // TRUSS2 + PROPERTY.TRUSS
    Membrane3,      // TRIAD3 + PROPERTY.MEM3
    Membrane4,      // QUAD4 + PROPERTY.MEM4 (one point, hourglass control)
    Shell3,         // TRIAD3 + PROPERTY.SHELL3 (C0 triangle)
    Shell4,         // QUAD4 + PROPERTY.SHELL4 (Belytschko-Tsay, hourglass control)
    Solid8Reduced,  // HEXA8 + PROPERTY.SOLID8 FULL_INT=OFF (one point + hourglass: the source's SOLID1)
    Solid8Full,     // HEXA8 + PROPERTY.SOLID8 FULL_INT=ON (eight points, selective-reduced)
    Tetra4,         // TETRA4 + PROPERTY.SOLID8 (constant strain)
};
int nodes_per_element(Formulation f);
const char* formulation_name(Formulation f);   // "SHELL4", "SOLID8 (FULL_INT=OFF)" ...

struct Property {
    std::string name;
    parser::SourceLoc loc;
    double thickness = 0;        // MEM*, SHELL*
    double area = 0;             // TRUSS
    double hourglass = 0.1;      // HOURGLASS_PAR
    int thickness_points = 3;    // SHELL* INT_POINT
    bool full_integration = false;   // SOLID8 FULL_INT
    // SOLID8 bulk viscosity (solids only): q = rho l |tr D| (quadratic l |tr D| + linear c) in
    // compression (von Neumann & Richtmyer 1950; the LS-DYNA defaults 1.5 and 0.06)
    double bulk_quadratic = 1.5;     // BULK_VISC_QUAD
    double bulk_linear = 0.06;       // BULK_VISC_LIN
};

struct Part {
    std::string name;            // path, e.g. "/DoTSID/Pelvis_fem/Pelvis_flesh"
    int id = 0;                  // PART ID (element tables refer to it)
    int fe_model = 0;            // index into FeModel::models
    int material = -1, property = -1;
    bool rigid = false;          // ISOLIN RIGID=ON or NULL: no stress; moves with its support body or RIGID_ELEMENT
    parser::SourceLoc loc;
};

// A block: elements of one formulation and one part, contiguous.
struct ElementBlock {
    Formulation formulation = Formulation::Solid8Reduced;
    int part = -1;
    int count = 0;
    std::vector<std::int32_t> nodes;   // count * nodes_per_element, element-major, node indices
    std::vector<std::int32_t> ids;     // element ids (messages, output)
    std::vector<std::int32_t> rows;    // deck line of each element's table row (messages)
    std::vector<double> mass_scale;    // per element: density factor of selective mass scaling
                                       // (MIN_STEP), empty when none; its step grows by sqrt(factor)
    bool inert = false;                // every element inside one rigid element: no forces, no time step
    std::vector<double> rot_alpha;     // SHELL4: per element, its rotational inertia factor (the nodal
                                       // inertia it lumps is alpha x its mass / 4; shell.cpp quad_alpha),
                                       // set with the lumped mass; empty otherwise
    parser::SourceLoc loc;             // the element table
};

// SUPPORT: nodes that move with a body; their forces and mass act on it.
struct Support {
    int body = -1;                     // -1: fixed in the reference space
    std::vector<std::int32_t> nodes;
    std::vector<Vec3> local;           // node positions in the body frame at t = 0
    parser::SourceLoc loc;
};

// RIGID_ELEMENT: nodes moving as one rigid body (RIGID_ELEMENTs sharing nodes merged into
// one). Free (no node supported): a 6-dof body integrated by fe::step (fe.cpp,
// rigid_step). A node supported on a body makes the whole group move with that body: its
// nodes are then a Support (their mass is the body's) and `body` names it; nothing of it
// is left for the time loop.
struct RigidElement {
    std::string name;                  // path of the (first) RIGID_ELEMENT
    std::vector<std::string> merged;   // paths of the RIGID_ELEMENTs merged into it
    parser::SourceLoc loc;
    int fe_model = 0;
    bool free = true;
    int body = -1;                     // not free: the supporting body (-1 the reference space)
    std::vector<std::int32_t> nodes;
    // Free only (about the centre of mass, reference-space axes at t = 0 = the body axes):
    double mass = 0;                   // sum of the nodal masses (mass scaling included)
    Vec3 com0 = Vec3::Zero();
    Mat3 inertia = Mat3::Zero();       // point masses + shell nodes' rotational inertia
    Mat3 inertia_inv = Mat3::Zero();
    std::vector<double> offset;        // 3 per node: X0 - com0
};

struct FeModelInfo {                   // one FE_MODEL of the deck
    std::string name;
    int system = 0;
    double reduction_factor = 0.9;     // CONTROL_FE_TIME_STEP
    double min_step = 0;               // mass scaling below it (0: none)
    double max_step = 0;               // MAX_STEP: the longest cycle, the penalty's step (0: none)
    int cycles = 0;                    // NR_OF_CYCLES (0: chosen from the Courant step)
    bool variable_step = false;        // TIME_STEP_MTH=VARIABLE
    bool hourglass = true;             // CONTROL_FE_MODEL HOURGLASS
    double settle_time = 0;            // INITIAL.FE_MODEL: pre-stressed start (0: none)
    double settle_damping = 0;         // its mass-proportional damping alpha (1/s)
    // The body whose rigid motion the free nodes start with (CRDSYS_OBJECT_1.MB BODY, else
    // the one body all its supports are on; -1: at rest, or CONTROL_FE_MODEL INITIAL_MOTION=REST)
    int initial_motion_body = -1;
    parser::SourceLoc loc;

    // The model's own step for a stable step dt_stable: x REDUCTION_FACTOR, at most MAX_STEP.
    double own_step(double dt_stable) const {
        const double dt = reduction_factor * dt_stable;
        return max_step > 0 && dt > 0 ? std::min(dt, max_step) : dt;
    }
};

struct FeModel {
    std::vector<FeModelInfo> models;
    // ---- nodes (global numbering over all FE models) ----
    std::vector<std::int32_t> node_ids;      // deck ids
    std::vector<std::int32_t> node_model;    // FE model of each node
    std::vector<double> x0;                  // 3 per node, reference space, t = 0
    std::vector<double> mass;                // lumped mass per node (kg), scaling included
    std::vector<double> added_mass;          // per node, by selective mass scaling
    std::vector<double> rot_inertia;         // per node: lumped rotational inertia (kg m^2, the same about
                                             // every axis) of the shell nodes, 0 for nodes without shells;
                                             // empty when no block is a shell (compute_rotational_inertia)
    // ---- elements ----
    std::vector<Part> parts;
    std::vector<Property> properties;
    std::vector<Material> materials;
    std::vector<ElementBlock> blocks;
    std::vector<Support> supports;
    std::vector<std::int8_t> node_supported; // 1 when a support (or a rigid part) drives the node
    std::vector<RigidElement> rigid_elements;
    std::vector<std::int32_t> node_rigid;    // per node: its free rigid element, -1 none; empty when none

    bool empty() const { return node_ids.empty(); }
    int node_count() const { return static_cast<int>(node_ids.size()); }
};

}  // namespace occ::solver::fe
