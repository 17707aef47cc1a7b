#pragma once
// PKM_ASSERT(condition, message): an invariant of pkmfem's own code (never a check of user
// input: that is a core::Error of kind input). Active where PKM_ENABLE_ASSERTIONS is defined
// (Debug and sanitizer builds, see cmake/PkmCompileOptions.cmake); a violated assertion
// prints the condition, the message and the place, and aborts.
#include <cstdio>
#include <cstdlib>

#if defined(PKM_ENABLE_ASSERTIONS)
#define PKM_ASSERT(condition, message)                                                                               \
  do {                                                                                                               \
    if (!(condition)) {                                                                                              \
      std::fprintf(stderr, "pkmfem: assertion failed: %s (%s) at %s:%d\n", #condition, message, __FILE__, __LINE__); \
      std::abort();                                                                                                  \
    }                                                                                                                \
  } while (false)
#else
#define PKM_ASSERT(condition, message) static_cast<void>(sizeof(!(condition)))
#endif
