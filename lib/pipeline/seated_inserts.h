// Inserts left in their host (`inserts: stay`, the default for a bare STEP input). A heat-set or
// threaded insert is part of the printed or moulded part it is seated in: a mechanic unscrews
// what is screwed into it and leaves it there (heating it out ruins the bore). So the insert's
// solids become its host's, the screws threaded into it are threaded into the host, and the
// plan has no step for it. Beyond the seeds (Costa 2018 plans every part; Giri 2019 and
// Srinivasan 2000 have no inserts). The seat is the joint inference's (geometry/joints.h: a
// binding fit of the insert's outer cylinder, else its largest overlap; no axis needed) or a
// stated `fit: [insert, host]`; an insert with no seat stays a part of its own.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

namespace apart {

// Adds the stated fits of parts named an insert to Assembly::seated_inserts, then merges every
// recorded insert into its host (pipeline/part_merge.h), the host keeping its name. Reports each
// (stage "inserts"). Returns how many inserts were seated.
size_t seat_inserts(Assembly& assembly, const Reporter& report);

}  // namespace apart
