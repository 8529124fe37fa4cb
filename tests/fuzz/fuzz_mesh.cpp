// Mesh files: OFF, OBJ, STL (ASCII and binary), PLY (ASCII and binary): model/mesh_io.h. The
// first byte picks the format, the rest is the file.
#include "fuzz_support.h"
#include "model/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* formats[] = {"off", "obj", "stl", "ply"};
  const std::string format = formats[data[0] % 4];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  return apart::fuzz::refuse_only_with_input_error([&] { apart::parse_mesh(text, format, "fuzz." + format); });
}
