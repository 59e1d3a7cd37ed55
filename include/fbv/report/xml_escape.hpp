// Text from input files inside XML, HTML and SVG: the five special characters escaped, and the
// control characters XML 1.0 forbids dropped (a lint message could carry them from a YAML file).
#pragma once

#include <string>
#include <string_view>

namespace fbv {

std::string escape_xml(std::string_view text);

}  // namespace fbv
