#pragma once
// A multibody contact surface placed in the reference space from its body's pose (origin
// position and rotation; the reference space's own surfaces, body -1, are given there).
// Shared by the multibody stages (contact.cpp) and the FE cycles (contact_fe.cpp), which see
// the bodies at different poses.
#include "solver/model/model.hpp"

namespace occ::solver::contact {

// Ellipsoid or cylinder: its centre c and axes R (world from local).
inline void place_centred(const Surface& s, const Vec3& body_pos, const Mat3& body_rot, Vec3& c, Mat3& R) {
    if (s.body < 0) {
        c = s.frame.origin;
        R = s.frame.rot;
        return;
    }
    c = body_pos + body_rot * s.frame.origin;
    R = body_rot * s.frame.rot;
}

// Plane: its P1 and edges e1 = P2 - P1, e2 = P3 - P1.
inline void place_plane(const Surface& s, const Vec3& body_pos, const Mat3& body_rot, Vec3& p1, Vec3& e1, Vec3& e2) {
    if (s.body < 0) {
        p1 = s.p1, e1 = s.e1, e2 = s.e2;
        return;
    }
    p1 = body_pos + body_rot * s.p1;
    e1 = body_rot * s.e1;
    e2 = body_rot * s.e2;
}

}  // namespace occ::solver::contact
