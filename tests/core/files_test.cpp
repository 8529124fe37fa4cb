// Reading inputs and writing outputs: the errors name the file and the system's reason, and an
// output is replaced whole or not at all.
#include "core/error.h"
#include "core/input_file.h"
#include "core/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace apart {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(auto&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("apart-files-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(FilesTest, WritesMakeTheFoldersAndReplaceTheFileWhole) {
  const std::string path = (dir / "a" / "b" / "table.csv").string();
  write_output_file(path, "x,y\n1,2\n", "table");
  EXPECT_EQ(slurp(path), "x,y\n1,2\n");
  write_output_file(path, "z\n", "table");
  EXPECT_EQ(slurp(path), "z\n");
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_EQ(read_input_file(path, "table"), "z\n");
}

TEST_F(FilesTest, AFolderInTheWayIsNamed) {
  fs::create_directories(dir / "plan.json");
  EXPECT_EQ(error_of([&] { write_output_file((dir / "plan.json").string(), "{}", "plan"); }),
            (dir / "plan.json").string() + ": cannot write the plan: this is a folder");
  // A file where a folder should be: the system's reason, not a filesystem_error.
  write_output_file((dir / "file").string(), "x", "scene");
  std::string message = error_of([&] { write_output_file((dir / "file" / "scene.gltf").string(), "{}", "scene"); });
  EXPECT_NE(message.find("cannot create the folder for the scene"), std::string::npos) << message;
  EXPECT_NE(message.find((dir / "file").string()), std::string::npos) << message;
}

TEST_F(FilesTest, DevicesAreWrittenInPlaceAndAFullOneSaysSo) {
  EXPECT_NO_THROW(write_output_file("/dev/null", "ignored", "plan"));
  if (fs::exists("/dev/full"))
    EXPECT_EQ(error_of([] { write_output_file("/dev/full", "x", "plan"); }), "/dev/full: cannot write the plan: No space left on device");
}

TEST_F(FilesTest, InputsThatAreNoFilesAreRefused) {
  EXPECT_EQ(error_of([&] { read_input_file((dir / "missing.yaml").string(), "assembly file"); }),
            (dir / "missing.yaml").string() + ": assembly file not found");
  EXPECT_EQ(error_of([&] { read_input_file(dir.string(), "assembly file"); }), dir.string() + ": assembly file is a folder, not a file");
  EXPECT_EQ(error_of([] { read_input_file("/dev/null", "mesh file"); }), "/dev/null: mesh file is not a regular file");
}

}  // namespace
}  // namespace apart
