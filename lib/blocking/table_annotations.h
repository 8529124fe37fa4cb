// An assembly's annotations (threads, fits, clips) applied to its blocking table, and the ones
// the table's cells cannot honour. Apart from blocking_table.h so that the table, and planning
// which reads it, see no assembly.
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"

#include <vector>

namespace apart {

// Threaded annotations as blockers in every cell: the screw holds its part. With an axis, the
// screw unscrews along it: in the cells of exactly that direction (single translations) its part
// no longer blocks it, so a thread the tessellation or an interference fit models as material
// does not keep it in; every other part still blocks it as the geometry says. A fit annotation
// makes its part and seat block each other everywhere but along the axis (the part leaving) and
// its opposite (the seat leaving): their overlap, which the geometry would read as blocking in
// those directions too, is the fit.
void apply_annotations(BlockingTable& table, const Assembly& assembly);
// Threaded and fit annotations whose axis is no cell's direction (continuous cells rarely have it; a
// finite set has it when it holds the CAD axes): their screws are not released.
std::vector<const Annotation*> axes_without_cells(const BlockingTable& table, const Assembly& assembly);

}  // namespace apart
