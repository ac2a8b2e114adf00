// Located errors for everything a user writes: `file:line:column: message`.
#pragma once

#include <stdexcept>
#include <string>

namespace cuik {

/// A position in an input file (1-based line and column; 0 when unknown).
struct SourceLocation {
  std::string file;  ///< path as the user gave it
  int line = 0;      ///< 1-based line
  int column = 0;    ///< 1-based column
};

/// `file:line:column` (or fewer parts when unknown).
std::string ToString(const SourceLocation& where);

/// An error in user input. what() is the full `file:line:column: message` text; the CLI prints it
/// and exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  /// Where the error is.
  const SourceLocation& where() const { return where_; }
  /// The message without the location.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace cuik
