// Joints apart cannot see as free translations, inferred from part names, from the fits of the
// B-rep's coaxial cylinders (geometry/coaxial_fits.h) and from what the exact check found.
// A threaded fastener is recognised by its name (nut, screw, bolt in several languages, or a
// standard designation: M3x8, ISO 4762, DIN 912, ...) and paired:
// - a nut with the shaft its bore fits (a thread fit: interference or nominal), else with the
//   part it overlaps most (a tessellated thread interferes with its bolt);
// - a screw or bolt without a nut with the non-fastener part its shank fits (its tapped or
//   tapping hole), else the one whose clearance hole it runs furthest through (its thread not
//   modelled; a head in a counterbore), else the one it overlaps most;
// - a retaining ring with the coaxial part nearest its radius (its groove), else the one it
//   overlaps most, else touches with the largest contact.
// Each becomes a `threaded` annotation [fastener, held]: the held part does not move while the
// fastener is in; where a fit gave the axis, the fastener unscrews along it (the held part does
// not block it in that direction, model/assembly.h). An interference fit between two parts neither named a fastener is a press fit
// (a bearing, a bushing, a dowel): kind "press_fit" [pressed, seat], the smaller part pressed out
// along the axis (in the sense of its collar, else the seat's open side) with a press (its tool).
// A part no fastener by name but with a thread size in it ("MK8 nozzle M6") whose nominal radius
// the B-rep has in a binding fit is screwed in: kind "fit" along the axis, with a wrench (either
// part unscrews from the other; a heat break in its block and its heatsink). The evidence is kept for people; nothing is applied
// unless asked (`--joints inferred`), and fasteners without a partner are reported, not guessed.
// Beyond the seeds: none of the three papers infers joints.
#pragma once

#include "geometry/check_assembly.h"

#include <optional>
#include <string>
#include <vector>

namespace apart {

enum class FastenerRole { none, nut, screw, retainer, insert };
// From a part name: "nut-3", "Mutter M5", "ISO 4032 M6" -> nut; "bolt-1", "M3x8 DIN 912",
// "vis CHC M4", "tornillo" -> screw; "circlip", "Sicherungsring", "retaining ring", "DIN 471" ->
// retainer (a ring in a groove: what it sits on does not move while it is there); "M3x5.7 heat
// set insert", "Gewindeeinsatz", "threaded insert", "helicoil" -> insert (melted or pressed into
// its host: it leaves only along its axis, out of the hole's open side; screws go into it).
FastenerRole fastener_role(const std::string& name);

// A spring clip by its name: "clip", "clips", "spring clip", "Klammer", "Federklammer",
// "agrafe", "molla" as a word ("5_clips-1", the Bambu hotend's). Its overlap with a part it is on
// is its spring (annotation kind "clip"); a retaining ring (an e-clip) is a retainer instead.
bool spring_clip_name(const std::string& name);

// A printed circuit board by its name: "PCB", "PCBA", "board", "Platine", "Leiterplatte" as a word
// ("PCB-1", "Main Board"), not one named for a board ("PCB spacer", "board mount"). Parts whose
// pins overlap one leave it along its normal.
bool board_name(const std::string& name);

struct InferredJoint {
  std::string kind = "threaded";  // or "press_fit", or "fit" (an insert in its host, a nozzle in its block)
  size_t fastener = 0, held = 0;  // part indices: `held` stays while `fastener` is in (press_fit: pressed, seat)
  std::string evidence;
  // Threaded, from a B-rep fit: the exact direction in which the fastener unscrews out, the fit's
  // axis towards a screw's head, away from a nut's bolt head (a retaining ring: away from its
  // shaft's widest coaxial cylinder), or (no head modelled) towards where the held part ends
  // sooner; none where nothing tells.
  std::optional<Vec3> axis;
  // A press fit whose interference no exact overlap confirmed (a part was not checked): listed,
  // not applied by --joints inferred.
  bool confirmed = true;
  // The tool --joints inferred gives the fastener where it has none: "press" for a press fit,
  // "heat" for an insert, "wrench" for a part screwed in that is no fastener (a nozzle).
  std::string tool;
  std::string seat;  // an insert's: why this host, without what the fit then means (pipeline/seated_inserts.h)
};

struct JointInference {
  std::vector<InferredJoint> joints;
  std::vector<std::string> unpaired;  // fasteners by name with no partner, and why
};

// `check` is check_assembly(assembly) before any clearance: the overlaps of tessellated threads
// and fits are evidence (and the contacts, for retaining rings), with the parts' B-rep cylinders.
JointInference infer_joints(const Assembly& assembly, const AssemblyCheck& check);

// The entry of assembly.dropped_joints that names the joint's parts (in either order), if any.
const Assembly::DroppedJoint* dropped_by(const Assembly& assembly, const InferredJoint& joint);

}  // namespace apart
