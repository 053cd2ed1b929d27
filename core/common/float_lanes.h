#pragma once
// FloatV: the widest float vector this build targets, for the models' per-pixel batch loops
// (atmosphere_model.h, ViewBatch): Float8 where the target has AVX2 (CMake option SKYRENDER_AVX2,
// on when the build machine has it), Float4 (SSE2, or plain floats) elsewhere. The lane width
// changes the speed, never the answer: every lane computes the same float operations in the same
// order whatever the width.
//
// FloatVector: either, for the functions written once for both (fast_exp.h, fast_angles.h, ...).
#include <concepts>

#include "core/common/float4.h"
#include "core/common/float8.h"

namespace skyrender {

#if defined(__AVX2__)
using FloatV = Float8;
#else
using FloatV = Float4;
#endif

template <class V>
concept FloatVector = std::same_as<V, Float4>
#if defined(__AVX2__)
                      || std::same_as<V, Float8>
#endif
    ;

// A batch's lanes are padded to a multiple of the widest vector any build uses, so that the
// padding does not depend on the build's ISA.
inline constexpr int kMaxFloatLanes = 8;
static_assert(kMaxFloatLanes % FloatV::kLanes == 0);

}  // namespace skyrender
