// MPFI's interval elementary functions as an fbv::ElementaryBackend, for `fbverify check
// --exact`: a replay whose sin, cos, tan, exp and log rest on MPFI's proven range enclosures
// (correctly rounded MPFR endpoints, exact extremum and pole analysis) instead of
// kTranscendentalAssumption. Lives above the core so that the core does not depend on MPFI.
#pragma once

#include "fbv/core/interval.hpp"

namespace fbv {

const ElementaryBackend& mpfi_backend();

}  // namespace fbv
