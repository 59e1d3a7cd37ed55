// The figures of fbverify region --out, per slice (paper Fig. 3 / Fig. 5): xi's contours, the
// cells where l > 0 is not excluded, the paper's level and the guaranteed region, as
// region-<slice>.svg with its data in region-<slice>.csv (xi_paper, xi_sound, l on the grid) and
// region-<slice>-cells.csv. When the guaranteed region is under a tenth of the view it also gets
// region-<slice>-sound.svg, zoomed on it. docs/region.md reads them.
#pragma once

#include <filesystem>

#include "fbv/region/region.hpp"

namespace fbv {

// Into an existing folder; each file through write_output_file (exit 3 when one cannot be written).
void write_region_figures(const RegionResult& r, const std::filesystem::path& dir);

}  // namespace fbv
