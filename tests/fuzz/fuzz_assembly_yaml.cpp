// Assembly files (YAML): model/assembly_io.h.
#include "fuzz_support.h"
#include "model/assembly_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return apart::fuzz::refuse_only_with_input_error([&] { apart::parse_assembly(text, "/tmp/apart-fuzz/assembly.yaml"); });
}
