// Optimal reciprocal collision avoidance in 3D (ORCA; J. van den Berg, S. J. Guy, M. Lin,
// D. Manocha, "Reciprocal n-body collision avoidance", ISRR 2009 / STAR 70, 2011): the half-space
// of velocities each of two agents may take so that, if both do, they do not collide within a
// time horizon, and the small linear programs that pick the velocity nearest a preferred one
// inside every half-space (as in the authors' RVO2-3D library). Pure geometry, no vehicle model.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "engine/types.h"

namespace swarm3d::controllers {

/// A half-space of permitted velocities: {v : ⟨normal, v − point⟩ ≥ 0}.
struct OrcaPlane {
  engine::Vec3 point;
  engine::Vec3 normal;  ///< unit
};

/// The ORCA half-space of agent A against agent B.
/// relative_position_m = p_B − p_A, velocity_m_s = v_A, other_velocity_m_s = v_B,
/// combined_radius_m = r_A + r_B (plus any margin), share = the part of the avoidance A takes
/// (½: reciprocal; 1: B is a static obstacle). Within combined_radius_m (already too close) the
/// plane separates the two within one step_s. When the relative velocity lies on the axis of the
/// velocity obstacle (an exact head-on), both agents deviate to their own right (z up), so two
/// agents meeting head on pass each other instead of braking to a standstill.
OrcaPlane OrcaHalfSpace(const engine::Vec3& relative_position_m, const engine::Vec3& velocity_m_s,
                        const engine::Vec3& other_velocity_m_s, double combined_radius_m,
                        double time_horizon_s, double step_s, double share);

/// The velocity nearest preferred_m_s with |v| ≤ max_speed_m_s inside every plane; when no such
/// velocity exists, the one that minimises the largest violation of any plane (RVO2-3D's
/// linearProgram3, then linearProgram4). Deterministic: planes are taken in the given order.
/// feasible (optional) is set to whether every plane holds. The first `hard` planes (static
/// obstacles) are never relaxed by the fallback.
engine::Vec3 SolveOrca(std::span<const OrcaPlane> planes, double max_speed_m_s,
                       const engine::Vec3& preferred_m_s, bool* feasible = nullptr,
                       size_t hard = 0);

}  // namespace swarm3d::controllers
