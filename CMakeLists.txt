cmake_minimum_required(VERSION 3.25)
project(rootdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROOTDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer harnesses (tests/fuzz): needs clang; builds the libraries instrumented and the harnesses
# only (preset `fuzz`). The normal builds replay the harnesses' corpus without it.
option(ROOTDEM_FUZZ "Build the libFuzzer harnesses with clang (ASan + UBSan)" OFF)
option(ROOTDEM_WITH_MPI "Build the MPI sweep backend when MPI is found" ON)
# Unity builds compile a target's sources in batches of eight, one translation unit each: the
# sanitizer build spent most of its time instrumenting the same inline code of the header-only
# libraries (CLI11, toml++, nlohmann/json) and of OpenCV's headers once per file; a batch does it
# once.
option(ROOTDEM_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${ROOTDEM_UNITY_BUILD})
set(ROOTDEM_ARCH "x86-64-v3" CACHE STRING "Target ISA level passed to -march (empty: compiler default)")

# Results must not depend on whether the compiler fuses a*b+c: golden-state hashes are shared by the
# Release and sanitizer builds, so floating-point contraction is off everywhere. No errno from
# sqrt and no FP traps lets the contact kernel be if-converted and vectorised; neither changes a
# single result (IEEE arithmetic per lane, no reassociation).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno -fno-trapping-math)
if(ROOTDEM_ARCH)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-march=${ROOTDEM_ARCH}")
  check_cxx_source_runs("int main(){ return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" ROOTDEM_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(ROOTDEM_HOST_HAS_AVX2)
    add_compile_options(-march=${ROOTDEM_ARCH})
  else()
    message(STATUS "rootdem: host lacks ${ROOTDEM_ARCH}; building for the compiler's default ISA")
  endif()
endif()
if(ROOTDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROOTDEM_FUZZ needs clang++ (libFuzzer): cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROOTDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc videoio)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
set(ROOTDEM_HAVE_MPI OFF)
if(ROOTDEM_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(ROOTDEM_HAVE_MPI ON)
  endif()
endif()
message(STATUS "rootdem: MPI sweep backend ${ROOTDEM_HAVE_MPI}")

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE ROOTDEM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ROOTDEM_GIT_COMMIT)
  set(ROOTDEM_GIT_COMMIT "unknown")
endif()

include_directories(${CMAKE_SOURCE_DIR})

# Data files the program finds relative to itself (plot scripts, scenes) are copied beside the
# build's binaries in the install layout, <build>/share/rootdem/<subdir>.
function(rootdem_copy_to_share target subdir)
  set(out ${CMAKE_BINARY_DIR}/share/rootdem/${subdir})
  add_custom_target(${target} ALL
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ARGN} ${out}
    DEPENDS ${ARGN}
    COMMENT "Copying ${subdir} files")
endfunction()

add_subdirectory(common)
add_subdirectory(sim)
if(ROOTDEM_FUZZ)
  add_subdirectory(analysis)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)
add_subdirectory(analysis)
# The Release build (what users run and the benchmarks measure) compiles the simulator and the
# image analysis file by file, as their benchmark figures were measured: batching lets the
# optimiser inline across files and so changes the hot loops' code. Other build types batch them.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_target_properties(rootdem_sim rootdem_analysis PROPERTIES UNITY_BUILD OFF)
endif()
add_subdirectory(workflow)
add_subdirectory(app)
add_subdirectory(plot)
add_subdirectory(experiments)

enable_testing()
add_subdirectory(tests)

include(cmake/precompiled_headers.cmake)
rootdem_precompile_tests()
rootdem_precompile_library(rootdem_analysis)
rootdem_precompile_library(rootdem_render)
rootdem_precompile_library(rootdem_workflow)
