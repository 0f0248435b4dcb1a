// The instruction-set tag of a translation unit (private to the library).
//
// The recursive kernels are compiled once per instruction set (the variants ELDYN_VARIANTS of
// CMakeLists.txt, cmake/eldyn_library.cmake) and chosen at run time (src/recursive/dispatch.cpp).
// Everything those kernels inline from a header lives in the namespace `eldyn::<...>::ELDYN_ISA`,
// so that the copies compiled with different flags never share a symbol (no ODR clash, no AVX-512
// code reached from the plain x86-64 path). The build names the kernels' tag
// (-DELDYN_ISA=x86_64_v3); any other translation unit gets a tag from its own flags.
#pragma once

#ifndef ELDYN_ISA
#if defined(__AVX512F__)
#define ELDYN_ISA tu_avx512
#elif defined(__AVX2__)
#define ELDYN_ISA tu_avx2
#elif defined(__AVX__)
#define ELDYN_ISA tu_avx
#else
#define ELDYN_ISA tu_base
#endif
#endif
