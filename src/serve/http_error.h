#pragma once
// An API refusal with its HTTP status (404 unknown session, 409 busy, 429 too many sessions, 503
// queue full). Bad request content stays pcmdm's BadInput error, answered as 400.
#include <stdexcept>
#include <string>

namespace pcmdm {

class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

}  // namespace pcmdm
