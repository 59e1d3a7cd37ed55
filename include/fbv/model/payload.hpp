// An uncertain payload rigidly attached to a link (the model file's `payload:` block,
// docs/model-format.md): a mass range, a box for its centre of mass in the link frame, and a
// bound on its rotational inertia about its own COM. The model's interval body carries the hull
// of every admissible payload, so one certificate covers them all; witnesses are attained at one
// admissible payload from a finite candidate set (mass ends x COM box corners x two inertias).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

// A range [a, b] of decimals from the input, as the enclosures of its two ends (the exact a and
// b lie in them, so a model built at an end's enclosure contains the model at that end).
struct DecimalRange {
  Interval low, high;
  Interval hull() const { return Interval(low.lower(), high.upper()); }
  bool is_point() const { return low == high; }
};

struct Payload {
  std::string link;
  DecimalRange mass;
  DecimalRange com[3];  // the COM box, in the link frame
  // The admissible rotational inertias about the payload's COM (link axes). Either a given
  // tensor (its enclosure) or, with `radius` rho, every inertia of a mass that lies within rho of
  // its COM: then I_aa = ∫ (r² − (a·r)²) dm <= m rho², so every principal moment is in [0, m rho²].
  std::optional<Matrix3<Interval>> tensor;
  Interval radius;

  // Where the link's frame sits: model body `body` (the link may be merged into a parent's
  // body through fixed or locked joints), at `in_body`; the body's inertia without the payload.
  int body = -1;
  Placement<Interval> in_body;
  Inertia<Interval> unloaded;

  bool is_point() const;
};

// One admissible payload, each part an enclosure of an exact admissible value.
struct PayloadPoint {
  Interval mass;
  Vector3<Interval> com;
  Matrix3<Interval> rotational;  // about its COM, link axes
};

// The payload's inertia about the link frame's origin, over every admissible payload (the hull).
Inertia<Interval> payload_inertia(const Payload& p);
// The inertia of one admissible payload about the link frame's origin.
Inertia<Interval> payload_inertia(const PayloadPoint& p);

// The witness candidates, in a fixed order: mass ends x COM box corners x {point mass; for
// `radius`, also a thin spherical shell of radius rho, I = 2/3 m rho² Id}; coincident ends once.
std::vector<PayloadPoint> payload_candidates(const Payload& p);

// The payload as recorded next to a witness: "payload.candidate" (its index in
// payload_candidates) and, for people, its mass and COM (midpoints).
std::vector<std::pair<std::string, double>> witness_entries(const std::vector<PayloadPoint>& candidates, int index);
// The candidate index recorded in a witness, if any.
std::optional<int> recorded_candidate(const std::vector<std::pair<std::string, double>>& witness);

}  // namespace fbv
