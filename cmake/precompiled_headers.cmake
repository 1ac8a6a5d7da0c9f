# Precompiled headers: the test suite's `.ci/run` builds the tree twice from nothing (Release and
# ASan + UBSan), and most of a test file's compile time is spent parsing GoogleTest, OpenCV and
# nlohmann/json, the same text in every file. One precompiled header serves every GoogleTest
# executable of a build (REUSE_FROM), and the libraries that parse OpenCV and JSON in most of their
# files get one each. ROOTDEM_PCH=OFF with ROOTDEM_UNITY_BUILD=OFF builds without them and
# file by file (to check that every file still includes what it uses).
option(ROOTDEM_PCH "Precompile the heavy third-party headers (build time only; no result changes)" ON)

set(ROOTDEM_PCH_STD_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <fstream> <map> <sstream> <string> <vector>)
set(ROOTDEM_PCH_IMAGE_HEADERS <opencv2/core.hpp> <opencv2/imgproc.hpp> ${CMAKE_SOURCE_DIR}/common/json.hpp)

# Every target defined in `dir` and the directories below it.
function(rootdem_targets_below dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    rootdem_targets_below(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# The shared test header: a static library of one empty file holds it; every executable that links
# GoogleTest reuses it. Reuse needs the same compile flags, which every target of a build shares
# (the flags are directory-wide); a target built otherwise would get GCC's -Winvalid-pch warning.
function(rootdem_precompile_tests)
  if(NOT ROOTDEM_PCH)
    return()
  endif()
  add_library(rootdem_test_pch STATIC ${CMAKE_SOURCE_DIR}/cmake/pch_anchor.cpp)
  target_link_libraries(rootdem_test_pch PRIVATE GTest::gtest opencv_core opencv_imgproc nlohmann_json::nlohmann_json
                                                 OpenMP::OpenMP_CXX)
  target_precompile_headers(rootdem_test_pch PRIVATE ${ROOTDEM_PCH_STD_HEADERS} ${ROOTDEM_PCH_IMAGE_HEADERS} <gtest/gtest.h>)
  rootdem_targets_below(${CMAKE_SOURCE_DIR}/tests test_targets)
  foreach(t IN LISTS test_targets)
    get_target_property(type ${t} TYPE)
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(type STREQUAL "EXECUTABLE" AND (libs MATCHES "GTest::"))
      target_precompile_headers(${t} REUSE_FROM rootdem_test_pch)
      # A precompiled header is used only where the macros it saw are the same: OpenMP's -fopenmp
      # defines _OPENMP, and most tests get it through rootdem_sim, so every test gets it. The
      # OpenCV include path is for GCC's fallback to the plain header if the precompiled one is
      # ever refused (-Winvalid-pch says so in the build log).
      target_link_libraries(${t} PRIVATE opencv_core nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
    endif()
  endforeach()
endfunction()

# A library's own precompiled header of the image and JSON headers it parses in most files.
function(rootdem_precompile_library target)
  if(ROOTDEM_PCH AND TARGET ${target})
    target_precompile_headers(${target} PRIVATE ${ROOTDEM_PCH_STD_HEADERS} ${ROOTDEM_PCH_IMAGE_HEADERS})
  endif()
endfunction()
