#include "fbv/problems/certified_constant.hpp"

#include <stdexcept>
#include <string>

#include "fbv/core/rounding.hpp"

namespace fbv {

const CertifiedConstant* ConstantsReport::find(ConstantId id) const {
  for (const auto& c : constants)
    if (c.id == id) return &c;
  return nullptr;
}

const CertifiedConstant& ConstantsReport::get(ConstantId id) const {
  if (const CertifiedConstant* c = find(id)) return *c;
  throw std::logic_error(std::string("the report has no ") + to_string(id) + ": it was not asked for");
}

std::optional<DerivedK> derived_k(const ConstantsReport& report) {
  const CertifiedConstant *k_g = report.find(ConstantId::kKg), *k_K = report.find(ConstantId::kKK),
                          *k_x = report.find(ConstantId::kKx);
  if (!k_g || !k_K || !k_x) return std::nullopt;
  RoundingScope rounding;
  const auto side = [&](double CertifiedConstant::*end) {
    return k_of_gravity_and_springs(Interval(k_g->*end), Interval(k_K->*end), Interval(k_x->*end));
  };
  return DerivedK{side(&CertifiedConstant::lower).lower(), side(&CertifiedConstant::upper).upper(),
                  k_g->valid && k_K->valid && k_x->valid};
}

}  // namespace fbv
