# Fuzz harnesses of every reader of untrusted bytes (README.md in this folder). In the normal
# (GCC) builds each harness is linked with a small replay driver and its kept corpus, past
# findings included, runs as a CTest; configured with -DROOTDEM_FUZZ=ON and clang they are libFuzzer
# programs (preset `fuzz`).
set(ROOTDEM_FUZZ_HARNESSES scene_toml bed_cache checkpoint snapshot image_header image_decode rsml)

add_library(rootdem_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(rootdem_fuzz_support PUBLIC rootdem_sim)
target_compile_definitions(rootdem_fuzz_support PUBLIC ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

foreach(h IN LISTS ROOTDEM_FUZZ_HARNESSES)
  if(ROOTDEM_FUZZ)
    set(target fuzz_${h})
    add_executable(${target} fuzz_${h}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${h})
    add_executable(${target} fuzz_${h}.cpp replay_main.cpp)
    # The kept corpus, and every input that once brought the harness down (regressions/<harness>/,
    # named after what it found; README.md lists them).
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    endif()
    add_test(NAME fuzz_replay_${h} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  target_link_libraries(${target} PRIVATE rootdem_fuzz_support rootdem_analysis)
endforeach()

# Seeds for the binary formats, written by the code that writes them (see README.md).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE rootdem_fuzz_support rootdem_analysis)

# The kept corpus must still reach the bed and checkpoint readers in today's formats.
if(NOT ROOTDEM_FUZZ)
  add_executable(fuzz_corpus_fresh corpus_fresh.cpp)
  target_link_libraries(fuzz_corpus_fresh PRIVATE rootdem_fuzz_support)
  add_test(NAME fuzz_corpus_fresh COMMAND fuzz_corpus_fresh ${CMAKE_CURRENT_SOURCE_DIR}/corpus/bed_cache
                                          ${CMAKE_CURRENT_SOURCE_DIR}/corpus/checkpoint)
  set_tests_properties(fuzz_corpus_fresh PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
