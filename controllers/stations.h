// Stations, not points: where several vehicles are sent to one point (a grid vertex that holds
// more than one vehicle, a rendezvous meeting point), each holds its own station around it,
// at least a safety distance from every other, decided locally from what the neighbours said.
#pragma once

#include <cstdint>
#include <span>

#include "engine/agent.h"
#include "engine/types.h"

namespace swarm3d::controllers {

/// No station held (a vehicle that has just been sent to a point).
constexpr int32_t kNoStation = -1;

/// A neighbour's station at the point this vehicle is sent to, as its last message said.
struct StationClaim {
  uint32_t id = 0;
  int32_t index = kNoStation;
};

/// Station `index` about the shared point base_m, spacing_m or more from every other station:
/// 0 is the point itself; then, for a vehicle that can hover, the points of a cubic lattice of
/// that spacing by distance from the point (1–6 at spacing_m, 7–18 at √2·spacing_m, ...); for
/// one that cannot stop (it loiters about the point), layers above and below it. Lattice points
/// outside `allowed` (the part of the region a vehicle can reach) are skipped, so every holder
/// of the same point finds the same stations near a wall.
engine::Vec3 StationPoint(const engine::Vec3& base_m, int32_t index, double spacing_m,
                          bool can_hover, const engine::Box& allowed);

/// The lowest station about base_m whose point no sighted vehicle is within keep_out_m of (what
/// a vehicle that has heard of no other holder sees for itself).
int32_t FreeStation(const engine::Observation& observation, const engine::Vec3& base_m,
                    double spacing_m, bool can_hover, const engine::Box& allowed,
                    double keep_out_m);

/// This vehicle's station among the holders of one point. Alone there it takes station 0. Else,
/// in id order, each holder keeps the station it holds unless a lower id holds it too; the
/// others take the lowest free stations in id order. Every holder that heard the same holders
/// computes the same assignment, so stations settle in the round after vehicles meet.
int32_t AssignStation(uint32_t self_id, int32_t held, std::span<const StationClaim> others);

}  // namespace swarm3d::controllers
