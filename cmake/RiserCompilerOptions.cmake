# Warnings, warnings-as-errors and sanitizers, applied through one interface target that every
# riser target links, so third-party code is not affected.
add_library(riser_compiler_options INTERFACE)
target_compile_options(riser_compiler_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough
  # Designated initializers leave members at their defaults on purpose; GCC 12 warns anyway.
  -Wno-missing-field-initializers
  # riser never reads errno after a math call nor the floating-point exception flags. Without
  # these two, every sqrt carries a branch to libm for the errno of a negative argument, and a
  # select between two computed values stays a branch (either arm might raise a flag), so no loop
  # with either vectorises. Neither changes a computed value.
  -fno-math-errno -fno-trapping-math)
if(RISER_WERROR)
  target_compile_options(riser_compiler_options INTERFACE -Werror)
endif()

set(riser_known_sanitizers none address undefined thread)
foreach(sanitizer IN LISTS RISER_SANITIZER)
  if(NOT sanitizer IN_LIST riser_known_sanitizers)
    message(FATAL_ERROR "RISER_SANITIZER: unknown sanitizer '${sanitizer}'; allowed: ${riser_known_sanitizers}")
  endif()
endforeach()
if("thread" IN_LIST RISER_SANITIZER AND "address" IN_LIST RISER_SANITIZER)
  message(FATAL_ERROR "RISER_SANITIZER: thread cannot be combined with address")
endif()
if(NOT RISER_SANITIZER STREQUAL "none")
  list(JOIN RISER_SANITIZER "," riser_sanitizer_flag)
  target_compile_options(riser_compiler_options INTERFACE
    -fsanitize=${riser_sanitizer_flag} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(riser_compiler_options INTERFACE -fsanitize=${riser_sanitizer_flag})
endif()
# Under ThreadSanitizer GCC warns once per translation unit that std::atomic_thread_fence is not
# modelled (-Wtsan, 84 times in the daemon's build). The fences are Boost.Asio's, in its fenced
# blocks and reference counts (riser's own code has none): a fence TSan does not model can only
# make it report a race that is not one, never hide one, and the suite's TSan phase reports
# none. Silenced so that a warning of riser's own is seen.
if("thread" IN_LIST RISER_SANITIZER AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(riser_compiler_options INTERFACE -Wno-tsan)
endif()

# gold links riser's executables in half the time of the default BFD ld (the release build's 102
# relinked in 7.0 s against 14.1 s here); both come with Debian's binutils.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=gold" RISER_LINKER_GOLD)
if(RISER_LINKER_GOLD)
  target_link_options(riser_compiler_options INTERFACE -fuse-ld=gold)
endif()

# GCC 12 at -O3 reports -Wrestrict for "literal" + std::string (GCC bug 105329, fixed in 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(riser_compiler_options INTERFACE -Wno-restrict)
endif()
