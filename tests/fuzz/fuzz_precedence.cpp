// Precedence files: precedence/and_or.h (load_precedence), into a planning Problem.
#include "fuzz_support.h"
#include "planning/precedence_problem.h"
#include "precedence/and_or.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = apart::fuzz::scratch_file(data, size, ".yaml");
  return apart::fuzz::refuse_only_with_input_error([&] {
    apart::PrecedenceModel m = apart::load_precedence(path);
    apart::make_problem(m, apart::ProblemOptions{});
  });
}
