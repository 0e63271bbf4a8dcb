#include "util/error.h"

namespace pcmdm {

void fail_input(const std::string& where, const std::string& what) {
  throw Error(ErrorKind::BadInput, where.empty() ? what : where + ": " + what);
}

void fail_internal(const std::string& what) { throw Error(ErrorKind::Internal, what); }

}  // namespace pcmdm
