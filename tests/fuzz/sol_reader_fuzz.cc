// libFuzzer target: the .sol box reader (ParseSolBoxes) on arbitrary text.
#include <string>

#include "fuzz_support.h"
#include "io/sol_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cuik::fuzz::ExpectOnlyInputErrors(
      [&] { cuik::ParseSolBoxes(std::string(cuik::fuzz::Text(data, size)), "fuzz.sol"); });
  return 0;
}
