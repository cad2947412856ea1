// The message of a failed validation (worldc/status_text.hpp).
#include <worldc/status_text.hpp>

#include <worldc/status.hpp>

namespace worldc {

std::string message_of(const Status& status) {
  std::string message = std::string("'") + status.element() + "' " + status.field() + " " + status.what();
  return *status.domain() ? message + " " + status.domain() : message;
}

}  // namespace worldc
