#include "controllers/orca.h"

#include <algorithm>
#include <cmath>

namespace swarm3d::controllers {

using engine::Cross;
using engine::Dot;
using engine::Norm;
using engine::Normalized;
using engine::SquaredNorm;
using engine::Vec3;

namespace {

constexpr double kEpsilon = 1e-9;

struct Line {
  Vec3 point;
  Vec3 direction;  // unit
};

// a unit vector normal to p pointing to A's right (z up); for B, whose p is −p, the opposite
Vec3 RightOf(const Vec3& p) {
  Vec3 right = Cross(p, Vec3{0, 0, 1});
  if (SquaredNorm(right) <= kEpsilon * SquaredNorm(p)) right = Cross(p, Vec3{1, 0, 0});
  return Normalized(right);
}

bool Violates(const OrcaPlane& plane, const Vec3& v) { return Dot(plane.normal, plane.point - v) > 0.0; }

// linearProgram1: the best velocity on a line, within the speed sphere and planes [0, count)
bool OnLine(std::span<const OrcaPlane> planes, size_t count, const Line& line, double radius,
            const Vec3& opt, bool direction_opt, Vec3& result) {
  const double dot = Dot(line.point, line.direction);
  const double discriminant = dot * dot + radius * radius - SquaredNorm(line.point);
  // the speed sphere misses the line
  if (discriminant < 0.0) return false;
  const double root = std::sqrt(discriminant);
  double t_left = -dot - root;
  double t_right = -dot + root;
  for (size_t i = 0; i < count; ++i) {
    const double numerator = Dot(planes[i].point - line.point, planes[i].normal);
    const double denominator = Dot(line.direction, planes[i].normal);
    if (denominator * denominator <= kEpsilon) {
      // the line is (almost) parallel to plane i: wholly inside or wholly outside it
      if (numerator > 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_left = std::max(t_left, t);
    } else {
      t_right = std::min(t_right, t);
    }
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    result = line.point + line.direction * (Dot(opt, line.direction) > 0.0 ? t_right : t_left);
  } else {
    const double t = std::clamp(Dot(line.direction, opt - line.point), t_left, t_right);
    result = line.point + line.direction * t;
  }
  return true;
}

// linearProgram2: the best velocity on plane `index`, within the sphere and planes [0, index)
bool OnPlane(std::span<const OrcaPlane> planes, size_t index, double radius, const Vec3& opt,
             bool direction_opt, Vec3& result) {
  const OrcaPlane& plane = planes[index];
  const double plane_dist = Dot(plane.point, plane.normal);
  const double radius_sq = radius * radius;
  // the speed sphere misses the plane
  if (plane_dist * plane_dist > radius_sq) return false;
  const double disc_radius_sq = radius_sq - plane_dist * plane_dist;
  const Vec3 disc_centre = plane.normal * plane_dist;
  if (direction_opt) {
    // the direction opt projected on the plane, to the edge of the disc
    const Vec3 projected = opt - plane.normal * Dot(opt, plane.normal);
    const double length_sq = SquaredNorm(projected);
    result = length_sq <= kEpsilon ? disc_centre
                                   : disc_centre + projected * std::sqrt(disc_radius_sq / length_sq);
  } else {
    // the point opt projected on the plane, then into the disc
    result = opt + plane.normal * Dot(plane.point - opt, plane.normal);
    if (SquaredNorm(result) > radius_sq) {
      const Vec3 off = result - disc_centre;
      result = disc_centre + off * std::sqrt(disc_radius_sq / SquaredNorm(off));
    }
  }
  for (size_t i = 0; i < index; ++i) {
    if (!Violates(planes[i], result)) continue;
    // the optimum lies on the line where plane i meets this plane
    const Vec3 cross = Cross(planes[i].normal, plane.normal);
    // parallel planes: plane i excludes all of this one
    if (SquaredNorm(cross) <= kEpsilon) return false;
    Line line;
    line.direction = Normalized(cross);
    const Vec3 line_normal = Cross(line.direction, plane.normal);
    line.point = plane.point + line_normal * (Dot(planes[i].point - plane.point, planes[i].normal) /
                                              Dot(line_normal, planes[i].normal));
    if (!OnLine(planes, i, line, radius, opt, direction_opt, result)) return false;
  }
  return true;
}

// linearProgram3: the best velocity within the sphere and every plane; returns the index of the
// first plane that made the program infeasible, or planes.size()
size_t InAllPlanes(std::span<const OrcaPlane> planes, double radius, const Vec3& opt,
                   bool direction_opt, Vec3& result) {
  if (direction_opt) {
    result = opt * radius;
  } else if (SquaredNorm(opt) > radius * radius) {
    result = Normalized(opt) * radius;
  } else {
    result = opt;
  }
  for (size_t i = 0; i < planes.size(); ++i) {
    if (!Violates(planes[i], result)) continue;
    const Vec3 before = result;
    if (!OnPlane(planes, i, radius, opt, direction_opt, result)) {
      result = before;
      return i;
    }
  }
  return planes.size();
}

// linearProgram4: from plane `begin` on, the velocity that minimises the largest violation
// (planes before `hard` are never relaxed, as RVO2 keeps its obstacle lines)
void LeastViolation(std::span<const OrcaPlane> planes, size_t begin, size_t hard, double radius,
                    Vec3& result) {
  double distance = 0.0;
  std::vector<OrcaPlane> projected;
  // when the hard planes cannot all be kept either, they are relaxed too
  if (begin < hard) hard = 0;
  for (size_t i = std::max(begin, hard); i < planes.size(); ++i) {
    if (Dot(planes[i].normal, planes[i].point - result) <= distance) continue;
    // the planes [0, i) as seen on plane i: the bisecting planes of each pair
    projected.clear();
    for (size_t j = 0; j < i; ++j) {
      if (j < hard) {
        projected.push_back(planes[j]);
        continue;
      }
      OrcaPlane plane;
      const Vec3 cross = Cross(planes[j].normal, planes[i].normal);
      if (SquaredNorm(cross) <= kEpsilon) {
        // parallel planes pointing the same way add nothing; opposite ones meet halfway
        if (Dot(planes[i].normal, planes[j].normal) > 0.0) continue;
        plane.point = (planes[i].point + planes[j].point) * 0.5;
      } else {
        const Vec3 line_normal = Cross(cross, planes[i].normal);
        plane.point = planes[i].point +
                      line_normal * (Dot(planes[j].point - planes[i].point, planes[j].normal) /
                                     Dot(line_normal, planes[j].normal));
      }
      plane.normal = Normalized(planes[j].normal - planes[i].normal);
      projected.push_back(plane);
    }
    const Vec3 before = result;
    // by construction the previous result is feasible here; rounding alone can make it fail
    if (InAllPlanes(projected, radius, planes[i].normal, true, result) < projected.size()) {
      result = before;
    }
    distance = Dot(planes[i].normal, planes[i].point - result);
  }
}

}  // namespace

OrcaPlane OrcaHalfSpace(const Vec3& relative_position_m, const Vec3& velocity_m_s,
                        const Vec3& other_velocity_m_s, double combined_radius_m,
                        double time_horizon_s, double step_s, double share) {
  const Vec3& p = relative_position_m;
  const Vec3 relative_velocity = velocity_m_s - other_velocity_m_s;
  const double dist_sq = SquaredNorm(p);
  const double radius = combined_radius_m;
  const double radius_sq = radius * radius;
  Vec3 unit_w;
  Vec3 u;
  if (dist_sq > radius_sq) {
    // apart: the velocity obstacle is the cone towards B truncated by the sphere of radius R/τ
    // about p/τ; u is the smallest change of relative velocity that leaves it
    const double inv_tau = 1.0 / time_horizon_s;
    const Vec3 w = relative_velocity - p * inv_tau;
    const double w_length_sq = SquaredNorm(w);
    const double dot = Dot(w, p);
    if (dot < 0.0 && dot * dot > radius_sq * w_length_sq) {
      // nearest the truncating sphere
      const double w_length = std::sqrt(w_length_sq);
      unit_w = w / w_length;
      u = unit_w * (radius * inv_tau - w_length);
    } else {
      // nearest the cone's side
      const double a = dist_sq;
      const double b = Dot(p, relative_velocity);
      const double c = SquaredNorm(relative_velocity) -
                       SquaredNorm(Cross(p, relative_velocity)) / (dist_sq - radius_sq);
      const double t = (b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
      const Vec3 w_cone = relative_velocity - p * t;
      const double w_length = Norm(w_cone);
      unit_w = w_length > kEpsilon * std::max(1.0, Norm(relative_velocity)) ? w_cone / w_length
                                                                             : RightOf(p);
      u = unit_w * (radius * t - w_length);
    }
  } else {
    // already closer than R: separate within one step
    const double inv_step = 1.0 / step_s;
    const Vec3 w = relative_velocity - p * inv_step;
    const double w_length = Norm(w);
    unit_w = w_length > kEpsilon ? w / w_length : RightOf(p);
    u = unit_w * (radius * inv_step - w_length);
  }
  // relative velocity must move by u; A takes its share
  return {velocity_m_s + u * share, unit_w};
}

Vec3 SolveOrca(std::span<const OrcaPlane> planes, double max_speed_m_s, const Vec3& preferred_m_s,
               bool* feasible, size_t hard) {
  Vec3 result;
  const size_t failed = InAllPlanes(planes, max_speed_m_s, preferred_m_s, false, result);
  if (failed < planes.size()) LeastViolation(planes, failed, hard, max_speed_m_s, result);
  if (feasible != nullptr) *feasible = failed == planes.size();
  return result;
}

}  // namespace swarm3d::controllers
