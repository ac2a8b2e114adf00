// libFuzzer target: the .world reader (ParseWorld) on arbitrary text. Mesh files it names are
// looked up relative to a folder that does not exist, so they are InputErrors too.
#include "fuzz_support.h"
#include "world/world_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cuik::fuzz::ExpectOnlyInputErrors(
      [&] { cuik::world::ParseWorld(cuik::fuzz::Text(data, size), "/nonexistent/fuzz.world", cuik::Params{}); });
  return 0;
}
