#pragma once
// Numbers as text in result files (CSV, step responses, the IOH and COCO
// exports): one definition.
#include <string>

namespace optbench {

// Shortest decimal text that reads back to the same double (std::to_chars),
// independent of the locale; "inf", "-inf", "nan" for non-finite values.
std::string round_trip_number(double v);

}  // namespace optbench
