#include "fbv/problems/certified_constant.hpp"

#include <stdexcept>
#include <string>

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

}  // namespace fbv
