// What the fuzz targets share: the rule that bad input may only end in an InputError (a clear
// file:line:column message); any other exception escapes and libFuzzer reports it as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "diag/diagnostic.h"

namespace cuik::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view Text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs body; an InputError is the expected outcome of malformed input and is swallowed.
template <typename Body>
void ExpectOnlyInputErrors(Body body) {
  try {
    body();
  } catch (const InputError&) {
  }
}

}  // namespace cuik::fuzz
