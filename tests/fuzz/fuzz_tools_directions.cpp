// Tools files ("Name -> Tool") and direction files ("x y z" lines): planning/assembly_problem.h
// and pipeline/pipeline.h. The first byte picks which.
#include "fuzz_support.h"
#include "pipeline/pipeline.h"
#include "planning/problem_options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string path = apart::fuzz::scratch_file(data + 1, size - 1, ".txt");
  return apart::fuzz::refuse_only_with_input_error([&] {
    if (data[0] % 3 == 0) apart::read_tools_file(path);
    else apart::read_direction_file(path, data[0] % 3 == 1 ? 3 : 2);
  });
}
