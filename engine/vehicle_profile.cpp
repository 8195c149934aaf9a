#include "engine/vehicle_profile.h"

namespace swarm3d::engine {

const std::vector<VehicleProfile>& BuiltinProfiles() {
  static const std::vector<VehicleProfile> kProfiles = [] {
    std::vector<VehicleProfile> p;
    // a small quadrotor: hovers, turns in place
    p.push_back({"quadrotor", Medium::kAir, 0.3, 1.5, 0.0, 5.0, 1.5, 1.5,
                 std::numeric_limits<double>::infinity(), 4.0, 1.4835});
    // a fixed-wing UAV with the thesis's chapter-6 limits (V_min 2, V_max 8, U_max 2)
    p.push_back({"fixed_wing", Medium::kAir, 0.6, 2.5, 2.0, 8.0, 2.0, 2.0, 2.0, 3.0, 1.0472});
    // a hovering AUV: slow, can hold station
    p.push_back({"hovering_auv", Medium::kWater, 0.5, 30.0, 0.0, 1.5, 0.8, 0.8,
                 std::numeric_limits<double>::infinity(), 0.5, 1.4835});
    // a torpedo AUV: must keep way on, pitch limited to ±30°
    p.push_back({"torpedo_auv", Medium::kWater, 0.4, 40.0, 0.5, 2.5, 0.3, 0.4,
                 std::numeric_limits<double>::infinity(), 0.5, 0.5236});
    return p;
  }();
  return kProfiles;
}

const VehicleProfile* FindProfile(std::string_view name) {
  for (const auto& p : BuiltinProfiles()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace swarm3d::engine
