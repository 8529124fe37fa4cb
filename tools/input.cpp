#include "input.h"

#include "core/error.h"
#include "geometry/clearance.h"
#include "model/assembly_io.h"
#include "geometry/repair.h"
#ifdef APART_WITH_STEP
#include "step/step_import.h"
#endif

#include <chrono>
#include <iomanip>
#include <iostream>

namespace apart::cli {

void add_input_options(CLI::App& command, InputOptions& options) {
  command.add_option("file", options.path, "assembly file (.yaml) or STEP assembly (.step, .stp)")->required();
  command.add_option("--clearance", options.clearance,
                     "shrink every solid by this distance (exact rational, assembly units) before checking");
  command.add_option("--exclude", options.exclude, "leave these parts out (comma separated)")->delimiter(',');
  command.add_option("--repair", options.repair, "repairs to apply: collapsed, holes, all (comma separated)")->delimiter(',');
  command.add_option("--deflection", options.deflection, "STEP: linear tessellation tolerance, mm")->capture_default_str();
  command.add_option("--angular", options.angular, "STEP: angular tessellation tolerance, radians")->capture_default_str();
}

namespace {

// Reports how long a loading stage took, on stderr when progress is on.
class StageTimer {
 public:
  StageTimer(bool on, std::string stage) : on_(on), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    if (!on_) return;
    std::chrono::duration<double> took = std::chrono::steady_clock::now() - start_;
    std::cerr << stage_ << ": " << std::fixed << std::setprecision(2) << took.count() << " s\n" << std::defaultfloat;
  }

 private:
  bool on_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Assembly load_input(const InputOptions& options) {
  std::string ext = options.path.substr(options.path.find_last_of('.') + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  Assembly assembly;
  if (!options.generator.family.empty()) {
    assembly = generate_assembly(options.generator, options.path);
  } else if (ext == "step" || ext == "stp") {
#ifdef APART_WITH_STEP
    StepImportOptions step;
    step.linear_deflection = options.deflection;
    step.angular_deflection = options.angular;
    step.progress = options.progress;
    StageTimer timer(options.progress, "import");
    assembly = import_step(options.path, step);
#else
    throw_input_error(options.path, 0, "this build of apart has no STEP support (APART_WITH_STEP=OFF)");
#endif
  } else {
    assembly = load_assembly(options.path);
  }
  exclude_parts(assembly, options.exclude);
  std::vector<std::string> repairs = assembly.repairs;
  repairs.insert(repairs.end(), options.repair.begin(), options.repair.end());
  if (!repairs.empty()) {
    RepairOptions repair;
    try {
      repair = parse_repairs(repairs);
    } catch (const std::invalid_argument& e) {
      throw_input_error(options.path, 0, e.what());
    }
    StageTimer timer(options.progress, "repair");
    for (const std::string& line : repair_assembly(assembly, repair).lines) std::cerr << "repair: " << line << "\n";
    assembly.repairs = repairs;
  }
  std::string clearance = options.clearance.empty() ? assembly.clearance : options.clearance;
  assembly.clearance.clear();
  if (!clearance.empty()) {
    Rational value;
    try {
      value = parse_rational(clearance);
    } catch (const std::invalid_argument& e) {
      throw_input_error(options.path, 0, std::string("bad clearance: ") + e.what());
    }
    if (value < 0) throw_input_error(options.path, 0, "clearance must not be negative");
    StageTimer timer(options.progress, "clearance");
    for (const std::string& line : apply_clearance(assembly, value).reduced) std::cerr << "clearance: " << line << "\n";
  }
  return assembly;
}

}  // namespace apart::cli
