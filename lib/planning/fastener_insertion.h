// Srinivasan & Gadh 2000, section 4: a sequence planned without the fasteners, then "the
// fasteners that need to be removed to disassemble" each of its components inserted before it.
#pragma once

#include "planning/problem.h"

#include <optional>
#include <string>
#include <vector>

namespace apart {

// Removal steps for `sequence` (parts in order) with the problem's fasteners present: before each
// part that cannot leave, the fewest remaining fasteners whose removal frees it (ties: the first
// in part order), each fastener taken as soon as it is free. The paper does not say which
// fasteners when several sets would do; fewest is our choice. None, with `why` set, when a part
// cannot be freed this way.
std::optional<std::vector<StepChoice>> insert_fasteners(const Problem& problem, const std::vector<size_t>& sequence,
                                                        std::string& why);

}  // namespace apart
