// Eigen, as every sdnav file includes it.
//
// Why not <Eigen/Core> directly: GCC 12's own AVX-512 headers start _mm512_undefined_ps() with the
// self-initialisation `__m512 __Y = __Y;`, and once Eigen's float GEMM (gemm_pack_lhs, ptranspose) is
// inlined into a caller, GCC reports "'__Y' may be used uninitialized" there, about 100 times per file
// on x86-64-v4 (GCC bug 105593, fixed in GCC 13). The value is undefined on purpose and never read.
// The warning is silenced for the intrinsics' and Eigen's own lines only, so a maybe-uninitialized
// value in sdnav's code still warns. The pragma covers only the first inclusion of <immintrin.h>
// in a translation unit, so sdnav includes Eigen only through here, and core/elementwise.h does so
// before ceres/jet.h (which includes Eigen itself).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Core>
#pragma GCC diagnostic pop
#else
#include <Eigen/Core>
#endif
