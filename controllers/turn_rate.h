// The heading loop's arithmetic, shared by guidance and the avoidance filter.
#pragma once

#include <algorithm>
#include <cmath>

namespace swarm3d::controllers {

/// v limited to [lo, hi]; hi wins when lo > hi (std::clamp leaves that undefined).
inline double Clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

/// A proportional turn rate, gain·error, saturating at rate_max and never stepping past the
/// error within one tick of dt_s.
inline double TurnRate(double gain, double error_rad, double rate_max, double dt_s) {
  const double limit = std::min(rate_max, std::abs(error_rad) / dt_s);
  return Clamp(gain * error_rad, -limit, limit);
}

}  // namespace swarm3d::controllers
