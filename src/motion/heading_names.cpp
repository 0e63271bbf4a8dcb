#include "motion/heading_names.h"

#include "util/error.h"

namespace pcmdm {

const char* heading_name(HeadingMode mode) {
  switch (mode) {
    case HeadingMode::Reference:
      return "reference";
    case HeadingMode::Robust:
      return "robust";
    case HeadingMode::None:
      return "none";
  }
  return "none";
}

HeadingMode heading_from_name(const std::string& name, const std::string& where) {
  if (name == "reference") return HeadingMode::Reference;
  if (name == "robust") return HeadingMode::Robust;
  if (name == "none") return HeadingMode::None;
  fail_input(where, "unknown heading mode '" + name + "'");
}

}  // namespace pcmdm
