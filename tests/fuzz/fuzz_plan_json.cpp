// Plan files from apart plan --json: planning/plan_file.h.
#include "fuzz_support.h"
#include "planning/plan_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return apart::fuzz::refuse_only_with_input_error([&] { apart::parse_plan_json(text, "fuzz.json"); });
}
