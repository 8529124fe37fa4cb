// STEP files (issue 34): step/step_import.h over small files, OpenCASCADE's reader and mesher
// included. A malformed file is refused with an InputError naming it; an OpenCASCADE exception
// that escapes, a crash, a hang past libFuzzer's timeout or undefined behaviour is a finding.
// Leaks are not checked for this target (scripts/sanitize.sh): OpenCASCADE keeps allocations in
// its own caches that LeakSanitizer reports; apart's own code is leak-checked by every other target.
#include "fuzz_support.h"
#include "step/step_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;  // small files: the parser's paths, not the mesher's time
  const std::string path = apart::fuzz::scratch_file(data, size, ".step");
  return apart::fuzz::refuse_only_with_input_error([&] { apart::import_step(path, apart::StepImportOptions{}); });
}
