# Common settings for every WireMesh target: warnings and the sanitizer preset.

function(wm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports a false positive inside OpenMesh's VectorT default
    # constructor (inlined std::vector::push_back of an uninitialised T()).
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(WM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

option(WM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WM_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset)" OFF)
if(WM_SANITIZE AND WM_SANITIZE_THREAD)
  message(FATAL_ERROR "WM_SANITIZE and WM_SANITIZE_THREAD cannot be combined (ASan and TSan exclude each other)")
endif()
if(WM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz preset (clang): every library instrumented for libFuzzer's
# coverage, with ASan and UBSan; the targets under tests/fuzz link the fuzzer.
option(WM_BUILD_FUZZ "Build the libFuzzer targets under tests/fuzz (clang; the fuzz preset)" OFF)
if(WM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WM_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WM_SANITIZE_THREAD)
  # Debian's libgomp is not built with TSan, so its barriers look like races;
  # the tsan test preset runs OpenMP on one thread and suppresses libgomp
  # (scripts/tsan.supp): what it checks is our threads — the UI thread, the
  # optimizer and integration workers — against each other.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# wm_add_library(name SOURCES ... DEPS ...)
function(wm_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  wm_set_warnings(${name})
endfunction()
