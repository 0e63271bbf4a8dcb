#pragma once
// HeadingMode by name, as model.json and the .pcd header store it.
#include <string>

#include "motion/features.h"

namespace pcmdm {

const char* heading_name(HeadingMode mode);  // "reference" | "robust" | "none"
// BadInput naming `where` for anything else.
HeadingMode heading_from_name(const std::string& name, const std::string& where);

}  // namespace pcmdm
