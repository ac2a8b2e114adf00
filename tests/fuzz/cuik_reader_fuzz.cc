// libFuzzer target: the .cuik reader (ParseCuik) on arbitrary text.
#include "expr/cuik_parser.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cuik::fuzz::ExpectOnlyInputErrors([&] { cuik::ParseCuik(cuik::fuzz::Text(data, size), "fuzz.cuik", cuik::Params{}); });
  return 0;
}
