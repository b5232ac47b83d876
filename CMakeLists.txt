cmake_minimum_required(VERSION 3.22)
project(feudalnav VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: benchmarks and episode runs are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FEUDALNAV_TSAN "Build with ThreadSanitizer" OFF)
option(FEUDALNAV_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FEUDALNAV_BUILD_SIM "Build the simulator (sim/)" ON)
option(FEUDALNAV_BUILD_TOOLS "Build the feudalnav command line" ON)
option(FEUDALNAV_BUILD_BENCHMARKS "Build the benchmarks (benchmarks/)" ON)
option(FEUDALNAV_FUZZ "Build the libFuzzer targets (tests/fuzz/; clang only) with ASan + UBSan" OFF)
option(FEUDALNAV_BUILD_PYTHON "Build the Python module (python/; needs pybind11-dev)" ON)
# The module is for Debian's python3 (with python3-pandas, python3-torch), not one a PATH puts
# first (pyenv, a venv): pass -DPython3_EXECUTABLE=... for another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for and tested with")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths under the checkout are hashed relative to it (and the sanitizer builds' -g does not
  # hash the working directory), so a second clone elsewhere, such as CI's, hits the same cache.
  set(FEUDALNAV_CCACHE ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${FEUDALNAV_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FEUDALNAV_CCACHE})
endif()

add_compile_options(-Wall -Wextra)
if(FEUDALNAV_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  # asio (the live-view servers) uses atomic_thread_fence, which GCC warns TSan does not model.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-tsan)
  endif()
  add_link_options(-fsanitize=thread)
endif()
if(FEUDALNAV_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FEUDALNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FEUDALNAV_FUZZ needs clang (libFuzzer): configure with -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything the targets link is instrumented for coverage; the targets add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
find_package(GTest REQUIRED)

add_subdirectory(framework)
if(FEUDALNAV_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(nets)
  add_subdirectory(actors)
  add_subdirectory(learning)
  add_subdirectory(eval)
endif()
if(FEUDALNAV_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
# Python loads the module into an uninstrumented interpreter: not under the sanitizers.
if(FEUDALNAV_BUILD_PYTHON AND FEUDALNAV_BUILD_SIM AND NOT FEUDALNAV_ASAN AND NOT FEUDALNAV_TSAN AND NOT FEUDALNAV_FUZZ)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
if(FEUDALNAV_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  endif()
endif()
