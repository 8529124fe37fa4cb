// Experiment configs: experiments/experiment_config.h (every dataset key through the pipeline's
// option schema, solver entries and their parameters, generator grids).
#include "experiments/experiment_config.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = apart::fuzz::scratch_file(data, size, ".yaml");
  return apart::fuzz::refuse_only_with_input_error([&] { apart::load_experiment(path); });
}
