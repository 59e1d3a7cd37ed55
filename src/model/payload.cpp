#include "fbv/model/payload.hpp"

#include <cmath>

#include "fbv/model/robot_model.hpp"

namespace fbv {
namespace {

// The inertia about the link origin of a mass m at c with inertia I_c about c, over intervals:
// I_o = I_c + m (|c|² Id − c cᵀ). The squares are computed as squares (a COM box straddling
// an axis must not give negative moments).
Inertia<Interval> about_link_origin(const Interval& m, const Vector3<Interval>& c, const Matrix3<Interval>& about_com) {
  Inertia<Interval> r;
  r.mass = m;
  r.first_moment = c * m;
  r.rotational = about_com;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    r.rotational(i, i) += m * (sqr(c[j]) + sqr(c[k]));
    for (int l = i + 1; l < 3; ++l) {
      const Interval off = m * (c[i] * c[l]);
      r.rotational(i, l) -= off;
      r.rotational(l, i) -= off;
    }
  }
  return r;
}

Interval squared_radius_times(const Interval& m, const Interval& rho) { return m * sqr(rho); }

}  // namespace

bool Payload::is_point() const {
  return mass.is_point() && com[0].is_point() && com[1].is_point() && com[2].is_point() &&
         (tensor || radius.upper() == 0.0);
}

Inertia<Interval> payload_inertia(const Payload& p) {
  RoundingScope rounding;
  const Interval m = p.mass.hull();
  const Vector3<Interval> c(p.com[0].hull(), p.com[1].hull(), p.com[2].hull());
  Matrix3<Interval> about_com;
  if (p.tensor) {
    about_com = *p.tensor;
  } else {
    // Symmetric with eigenvalues in [0, r]: e_iᵀ I e_i is in [0, r], and I_ij = (uᵀ I u − vᵀ I v)/2
    // with u, v = (e_i ± e_j)/√2 is in [−r/2, r/2].
    const Interval r = squared_radius_times(m, p.radius);
    const Interval half = r / Interval(2.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) about_com(i, j) = i == j ? Interval(0.0, r.upper()) : Interval(-half.upper(), half.upper());
  }
  return about_link_origin(m, c, about_com);
}

Inertia<Interval> payload_inertia(const PayloadPoint& p) {
  RoundingScope rounding;
  return about_link_origin(p.mass, p.com, p.rotational);
}

std::vector<PayloadPoint> payload_candidates(const Payload& p) {
  RoundingScope rounding;
  auto ends = [](const DecimalRange& r) {
    return r.is_point() ? std::vector<Interval>{r.low} : std::vector<Interval>{r.low, r.high};
  };
  std::vector<PayloadPoint> out;
  for (const Interval& m : ends(p.mass))
    for (const Interval& x : ends(p.com[0]))
      for (const Interval& y : ends(p.com[1]))
        for (const Interval& z : ends(p.com[2])) {
          PayloadPoint c{m, Vector3<Interval>(x, y, z), p.tensor ? *p.tensor : Matrix3<Interval>::Zero()};
          out.push_back(c);
          if (!p.tensor && p.radius.upper() > 0.0) {  // a thin spherical shell of radius rho
            const Interval shell = Interval(2.0) / Interval(3.0) * squared_radius_times(m, p.radius);
            c.rotational = Matrix3<Interval>::Identity() * shell;
            out.push_back(c);
          }
        }
  return out;
}

std::vector<std::pair<std::string, double>> witness_entries(const std::vector<PayloadPoint>& candidates, int index) {
  const PayloadPoint& c = candidates.at(index);
  RoundingScope rounding;  // the same doubles whichever mode the caller is in
  return {{"payload.candidate", index},
          {"payload.mass", c.mass.midpoint()},
          {"payload.com_x", c.com[0].midpoint()},
          {"payload.com_y", c.com[1].midpoint()},
          {"payload.com_z", c.com[2].midpoint()},
          {"payload.inertia_trace", c.rotational(0, 0).midpoint() + c.rotational(1, 1).midpoint() + c.rotational(2, 2).midpoint()}};
}

std::optional<int> recorded_candidate(const std::vector<std::pair<std::string, double>>& witness) {
  for (const auto& [name, value] : witness)
    if (name == "payload.candidate" && value >= 0 && value == std::floor(value)) return static_cast<int>(value);
  return std::nullopt;
}

RobotModel with_payload(const RobotModel& robot, const Payload& payload) {
  RobotModel r = robot;
  r.payload = payload;
  r.payload->body = robot.payload->body;
  r.payload->in_body = robot.payload->in_body;
  r.payload->unloaded = robot.payload->unloaded;
  RoundingScope rounding;
  Inertia<Interval> body = r.payload->unloaded;
  body += act(r.payload->in_body, payload_inertia(payload));
  r.rigid.bodies[r.payload->body] = body;
  r.total_mass = Interval(0.0);
  for (const auto& [name, mass] : r.link_masses) r.total_mass += mass;
  r.total_mass += payload.mass.hull();
  for (std::size_t k = 0; k < r.weight_cancelled.size(); ++k)
    r.cancelled_weight[k] = -(r.total_mass * r.rigid.gravity.dot(r.rigid.joints[r.weight_cancelled[k]].axis));
  return r;
}

RobotModel at_payload(const RobotModel& robot, const PayloadPoint& point) {
  Payload p = *robot.payload;
  p.mass = {point.mass, point.mass};
  for (int k = 0; k < 3; ++k) p.com[k] = {point.com[k], point.com[k]};
  p.tensor = point.rotational;
  return with_payload(robot, p);
}

}  // namespace fbv
