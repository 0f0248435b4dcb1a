// ELDYN_API marks what the shared library exports. Everything else in it is hidden
// (-fvisibility=hidden), so that the library's own Eigen and kernel code can never be mixed
// with a program's copies compiled with other flags.
#pragma once

#define ELDYN_API __attribute__((visibility("default")))
