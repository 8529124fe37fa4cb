// Joints apart cannot see as free translations, inferred from names and from what the exact
// check found. A threaded fastener is recognised by its name (nut, screw, bolt in several
// languages, or a standard designation: M3x8, ISO 4762, DIN 912, ...) and paired with the part
// its tessellated thread interferes with: a nut with the part it overlaps most (the bolt or rod
// it is screwed on), a screw or bolt without a nut with the non-fastener part it overlaps most
// (the part it is screwed into), a retaining ring with the part it overlaps most or else touches
// with the largest contact (its shaft or bore). Each becomes a `threaded` annotation [fastener, held]: the held
// part does not move while the fastener is in. The evidence is kept for people; nothing is applied
// unless asked (`--joints inferred`), and fasteners without a partner are reported, not guessed.
// Beyond the seeds: none of the three papers infers joints.
#pragma once

#include "geometry/check_assembly.h"

#include <string>
#include <vector>

namespace apart {

enum class FastenerRole { none, nut, screw, retainer };
// From a part name: "nut-3", "Mutter M5", "ISO 4032 M6" -> nut; "bolt-1", "M3x8 DIN 912",
// "vis CHC M4", "tornillo" -> screw; "circlip", "Sicherungsring", "retaining ring", "DIN 471" ->
// retainer (a ring in a groove: what it sits on does not move while it is there).
FastenerRole fastener_role(const std::string& name);

struct InferredJoint {
  std::string kind = "threaded";
  size_t fastener = 0, held = 0;  // part indices: `held` stays while `fastener` is in
  std::string evidence;
};

struct JointInference {
  std::vector<InferredJoint> joints;
  std::vector<std::string> unpaired;  // fasteners by name with no partner, and why
};

// `check` is check_assembly(assembly) before any clearance: the overlaps of tessellated threads
// and fits are the evidence (and the contacts, for retaining rings).
JointInference infer_joints(const Assembly& assembly, const AssemblyCheck& check);

}  // namespace apart
