#include "diag/diagnostic.h"

namespace cuik {

std::string ToString(const SourceLocation& where) {
  std::string s = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    s += ':' + std::to_string(where.line);
    if (where.column > 0) s += ':' + std::to_string(where.column);
  }
  return s;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(ToString(where) + ": " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace cuik
