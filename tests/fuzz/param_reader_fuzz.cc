// libFuzzer target: the .param reader (ParseParams) on arbitrary text.
#include "fuzz_support.h"
#include "param/param_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cuik::fuzz::ExpectOnlyInputErrors([&] { cuik::ParseParams(cuik::fuzz::Text(data, size), "fuzz.param"); });
  return 0;
}
