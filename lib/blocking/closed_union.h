// Whether a direction lies in the interior of a union of closed convex cones, exactly. The cones
// of convolution patches (geometry/convolution.h) are spanned by flat patches that meet along
// their edges, so neighbouring cones share boundary arcs and corners: a direction on such an arc
// is in no open cone, yet in the interior of their union, where the pair blocks.
#pragma once

#include "core/integer_vector.h"

#include <vector>

namespace apart {

// `cones`: each {x : n.x <= 0 for its normals n}, every one holding `d`. True when some
// neighbourhood of d lies in their union: one cone holds d in its interior, or around d the cones'
// tangent sectors (the half-planes of the normals with n.d = 0, in the plane orthogonal to d)
// cover every direction of that plane.
bool inside_union_of_closed_cones(const IntegerVector& d, const std::vector<std::vector<IntegerVector>>& cones);

}  // namespace apart
