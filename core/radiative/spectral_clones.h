#pragma once
// SKYRENDER_SPECTRAL_CLONES: compiles a function twice, for the default x86-64 ISA and for AVX2, and
// picks one when the program is loaded (GCC's target_clones, an ifunc). Why: the solver's inner
// loops run over the 48 float samples of a spectrum (float_spectrum.h); with AVX2 they run 8 lanes
// wide instead of SSE2's 4, and the precomputation takes ~25 % less CPU (T = 10: 18.6-19.8 s ->
// 14.2-14.4 s, build/bench/bake_phases 10, back to back at load average 3-4.7). The same bits: AVX2 without
// FMA ("avx2" does not enable it) does each lane's multiplications and additions exactly as SSE2
// does, in the same order (no fused multiply-add, no reassociation: the build has no -ffast-math),
// which the bake's byte-identical LUT checks (tests/sky/perez_lut/reference_comparison_test.cpp).
// What such a function calls is compiled for its target only when inlined into it (lambdas, the
// march template): mark the hot ones SKYRENDER_ALWAYS_INLINE.
// Not under AddressSanitizer (scripts/test-sanitize.sh): not tried there (an ifunc resolver runs
// while the loader relocates the program, before the sanitizer's runtime has started), and that
// build gives the same bits with the default ISA alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
#define SKYRENDER_SPECTRAL_CLONES __attribute__((target_clones("avx2", "default")))
#define SKYRENDER_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SKYRENDER_SPECTRAL_CLONES
#define SKYRENDER_ALWAYS_INLINE
#endif
