# Tests of the rootdem program as users run it: commands, exit codes, files, sweeps, resume. The
# workflow library's own tests are in tests/workflow.

# One test executable that runs the built program: SOURCES, extra LIBS, its CTest LABEL and TIMEOUT.
function(rootdem_command_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  # Passive waiting: the program's OpenMP threads and the test's own do not spin against each other.
  rootdem_gtest_suite(${name} SOURCE_DIR LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ENVIRONMENT "OMP_WAIT_POLICY=passive"
                      LIBS rootdem_test_support nlohmann_json::nlohmann_json ${T_LIBS} SOURCES ${T_SOURCES})
  target_compile_definitions(${name} PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>")
  add_dependencies(${name} rootdem)
endfunction()

rootdem_command_test(app_tests LABEL app TIMEOUT 600
  SOURCES test_simulate_command.cpp test_sweep_command.cpp test_study_command.cpp test_exit_codes.cpp
  LIBS rootdem_workflow pugixml::pugixml)
if(ROOTDEM_HAVE_MPI)
  target_compile_definitions(app_tests PRIVATE ROOTDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# `rootdem analyze`: runs the built program on images the test generates and on bad inputs.
rootdem_command_test(rootdem_app_analyze_tests LABEL app TIMEOUT 600 SOURCES analyze_command_test.cpp LIBS ${OpenCV_LIBS})

# `rootdem report` and `rootdem compare` on tiny scenes (a few seconds each in Release).
rootdem_command_test(rootdem_app_report_tests LABEL app TIMEOUT 600 SOURCES test_report_command.cpp)

# `rootdem study flexibility --quick` end to end (an ensemble: Release build only, label ensemble).
rootdem_command_test(rootdem_app_ensemble_tests LABEL ensemble TIMEOUT 600 SOURCES test_study_flexibility.cpp)

# Negative and positive controls of the validation report's checks: small ensembles run through
# `rootdem report`. Label `ensemble`, Release build only (far too slow under the sanitizers).
if(NOT ROOTDEM_SANITIZE)
  rootdem_command_test(report_control_tests LABEL ensemble TIMEOUT 900 SOURCES test_report_controls.cpp)
endif()
