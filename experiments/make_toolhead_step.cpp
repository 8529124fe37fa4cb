// Writes datasets/toolhead-33/toolhead.step: a 3D printer's direct-drive toolhead of 33 parts,
// made for apart (the 33-part, 50k-triangle extruder of issue 14 is not in the shared data): a
// V6-style hotend (heater block, nozzle and heat break threaded into it, the heat break threaded
// into a finned heatsink, heater cartridge, thermistor, two grub screws), the heatsink screwed to
// the carriage plate, a NEMA 17 motor screwed to the plate from below, a fan and a part-cooling
// duct screwed to the plate, a cable bracket, a bowden coupler threaded into the plate, an idler
// bearing on a pin. Threaded holes are modelled at their tap-drill radius (1.25 for M3, 2.5 for
// M6), so a screw's nominal radius interferes with them, as in most CAD; clearance holes have 0.1
// mm of play. Every cylinder is along z.
//
//   build/experiments/make_toolhead_step datasets/toolhead-33/toolhead.step
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax2.hxx>

#include "named_parts_step.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Hole {
  double x, y, z0, z1, r;
};
struct Segment {  // of a stack of coaxial cylinders
  double z0, z1, r;
};

TopoDS_Shape cylinder(double x, double y, double z0, double z1, double r) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}
TopoDS_Shape cut(const TopoDS_Shape& from, const std::vector<Hole>& holes) {
  TopoDS_Shape s = from;
  for (const Hole& h : holes) {
    BRepAlgoAPI_Cut op(s, cylinder(h.x, h.y, h.z0, h.z1, h.r));
    if (!op.IsDone()) throw std::runtime_error("cut failed");
    s = op.Shape();
  }
  return s;
}
TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1, const std::vector<Hole>& holes = {}) {
  return cut(BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape(), holes);
}
TopoDS_Shape stack(double x, double y, const std::vector<Segment>& segments, const std::vector<Hole>& holes = {}) {
  TopoDS_Shape s = cylinder(x, y, segments[0].z0, segments[0].z1, segments[0].r);
  for (size_t k = 1; k < segments.size(); ++k) {
    BRepAlgoAPI_Fuse op(s, cylinder(x, y, segments[k].z0, segments[k].z1, segments[k].r));
    if (!op.IsDone()) throw std::runtime_error("fuse failed");
    s = op.Shape();
  }
  return cut(s, holes);
}
// An M3 socket head screw standing along +z: head [head_z, head_z + 3] below, shank above (or the other way).
TopoDS_Shape screw_up(double x, double y, double head_bottom, double shank_top) {
  return stack(x, y, {{head_bottom, head_bottom + 3, 2.75}, {head_bottom + 3, shank_top, 1.5}});
}
TopoDS_Shape screw_down(double x, double y, double shank_bottom, double head_bottom) {
  return stack(x, y, {{shank_bottom, head_bottom, 1.5}, {head_bottom, head_bottom + 3, 2.75}});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_toolhead_step OUT.step\n");
    return 2;
  }
  const double tap3 = 1.25, free3 = 1.6, tap6 = 2.5;
  std::vector<std::pair<std::string, TopoDS_Shape>> parts;
  auto add = [&](const std::string& name, const TopoDS_Shape& s) { parts.emplace_back(name, s); };

  // The carriage plate, z 40..45, and what is screwed into it.
  const double hx = -15, hy = 0;  // the hotend's axis
  std::vector<Hole> plate_holes = {{hx, hy, 40, 45, tap6}, {-25, 15, 40, 45, tap3}};
  for (double x : {-21.0, -9.0})
    for (double y : {-6.0, 6.0}) plate_holes.push_back({x, y, 40, 45, free3});
  for (double x : {5.5, 36.5})
    for (double y : {-15.5, 15.5}) plate_holes.push_back({x, y, 40, 45, free3});
  for (double y : {-16.0, 16.0}) plate_holes.push_back({-34, y, 40, 45, tap3});
  for (double x : {-21.0, -5.0}) plate_holes.push_back({x, -17, 40, 45, tap3});
  for (double x : {15.0, 25.0}) plate_holes.push_back({x, 0, 40, 45, tap3});
  add("carriage plate", box(-42, -22, 40, 45, 22, 45, plate_holes));
  add("PC4-M6 bowden coupler", stack(hx, hy, {{42, 45, 3}, {45, 52, 5}}, {{hx, hy, 41, 53, 2.1}}));
  add("623 idler bearing", stack(-25, 15, {{45, 49, 5}}, {{-25, 15, 44, 50, 1.55}}));
  add("ISO 4762 M3x8 idler pin", screw_down(-25, 15, 41, 49));

  // The motor on the plate, screwed from below into its tapped face.
  std::vector<Hole> motor_holes;
  for (double x : {5.5, 36.5})
    for (double y : {-15.5, 15.5}) motor_holes.push_back({x, y, 45, 50, tap3});
  add("NEMA 17 stepper motor", box(0, -21, 45, 42, 21, 85, motor_holes));
  int n = 0;
  for (double x : {5.5, 36.5})
    for (double y : {-15.5, 15.5}) add("ISO 4762 M3x10 motor screw " + std::to_string(++n), screw_up(x, y, 37, 50));
  add("motor connector", box(42, -8, 55, 46, 8, 70));

  // The hotend: heatsink (core r 8, seven fins r 12, top flange r 12 with four tapped holes).
  std::vector<Segment> sink = {{12, 14, 8}};
  for (int f = 0; f < 7; ++f) {
    const double z = 14 + 3 * f;
    sink.push_back({z, z + 1, 12});
    sink.push_back({z + 1, z + 3, 8});
  }
  sink.back().z1 = 36;
  sink.push_back({36, 40, 12});
  std::vector<Hole> sink_holes = {{hx, hy, 11, 41, 3}};  // the heat break's M7 at its tap drill
  for (double x : {-21.0, -9.0})
    for (double y : {-6.0, 6.0}) sink_holes.push_back({x, y, 34, 40, tap3});
  add("E3D V6 heatsink", stack(hx, hy, sink, sink_holes));
  n = 0;
  for (double x : {-21.0, -9.0})
    for (double y : {-6.0, 6.0}) add("ISO 4762 M3x8 heatsink screw " + std::to_string(++n), screw_down(x, y, 37, 45));
  add("V6 heat break M6/M7", stack(hx, hy, {{4, 10, 3}, {10, 12, 1.5}, {12, 30, 3.5}}, {{hx, hy, 3, 31, 1}}));
  add("heater block", box(-23, -6, 0, -7, 10, 10,
                          {{hx, hy, 0, 10, tap6}, {hx, 6, 0, 10, 3.05}, {-10, -3, 0, 10, 1.05}, {-20, -3, 0, 6, tap3}, {-10, 3, 0, 6, tap3}}));
  add("MK8 nozzle M6", stack(hx, hy, {{-5, -3, 1.5}, {-3, 0, 4}, {0, 4, 3}}, {{hx, hy, -6, 5, 0.5}}));
  add("heater cartridge 6x20", stack(hx, 6, {{0, 12, 3}}));
  add("thermistor cable clip", box(-7, -4, 2, -5, 4, 8));
  add("thermistor 104GT", stack(-10, -3, {{-1, 11, 1}}));
  add("ISO 4026 M3x4 grub screw 1", stack(-20, -3, {{0, 4, 1.5}}));  // from below, clamping the thermistor's and the cartridge's sides
  add("ISO 4026 M3x4 grub screw 2", stack(-10, 3, {{0, 4, 1.5}}));

  // Fan beside the heatsink and its guard; duct; cable bracket: all screwed to the plate from below.
  add("4010 fan", box(-40, -20, 18, -28, 20, 40, {{-34, -16, 18, 40, free3}, {-34, 16, 18, 40, free3}}));
  add("fan guard", box(-42, -20, 18, -40, 20, 40));
  add("ISO 4762 M3x25 fan screw 1", screw_up(-34, -16, 15, 44));
  add("ISO 4762 M3x25 fan screw 2", screw_up(-34, 16, 15, 44));
  add("part cooling duct", box(-26, -22, 0, 0, -12, 40, {{-21, -17, 0, 40, free3}, {-5, -17, 0, 40, free3}}));
  add("ISO 4762 M3x45 duct screw 1", screw_up(-21, -17, -3, 44));
  add("ISO 4762 M3x45 duct screw 2", screw_up(-5, -17, -3, 44));
  add("cable chain bracket", box(10, -8, 34, 30, 8, 40, {{15, 0, 34, 40, free3}, {25, 0, 34, 40, free3}}));
  add("ISO 4762 M3x10 bracket screw 1", screw_up(15, 0, 31, 44));
  add("ISO 4762 M3x10 bracket screw 2", screw_up(25, 0, 31, 44));

  if (!write_named_parts(argv[1], "toolhead", parts)) {
    std::fprintf(stderr, "make_toolhead_step: could not write %s\n", argv[1]);
    return 1;
  }
  std::printf("%zu parts written to %s\n", parts.size(), argv[1]);
  return 0;
}
