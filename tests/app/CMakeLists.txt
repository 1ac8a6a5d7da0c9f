# Tests of the rootdem program as users run it: commands, exit codes, files, sweeps, resume. The
# workflow library's own tests are in tests/workflow.
add_executable(app_tests
  test_simulate_command.cpp
  test_sweep_command.cpp
  test_study_command.cpp
  test_exit_codes.cpp
)
target_link_libraries(app_tests PRIVATE rootdem_workflow rootdem_test_support pugixml::pugixml GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(ROOTDEM_HAVE_MPI)
  target_compile_definitions(app_tests PRIVATE ROOTDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(app_tests rootdem)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# `rootdem analyze`: runs the built program on images the test generates and on bad inputs.
add_executable(rootdem_app_analyze_tests analyze_command_test.cpp)
target_link_libraries(rootdem_app_analyze_tests PRIVATE rootdem_test_support GTest::gtest_main ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_analyze_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>")
add_dependencies(rootdem_app_analyze_tests rootdem)
gtest_discover_tests(rootdem_app_analyze_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# `rootdem report` and `rootdem compare` on tiny scenes (a few seconds each in Release).
add_executable(rootdem_app_report_tests test_report_command.cpp)
target_link_libraries(rootdem_app_report_tests PRIVATE rootdem_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_report_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(rootdem_app_report_tests rootdem)
gtest_discover_tests(rootdem_app_report_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# `rootdem study flexibility --quick` end to end (an ensemble: Release build only, label ensemble).
add_executable(rootdem_app_ensemble_tests test_study_flexibility.cpp)
target_link_libraries(rootdem_app_ensemble_tests PRIVATE rootdem_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_ensemble_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(rootdem_app_ensemble_tests rootdem)
gtest_discover_tests(rootdem_app_ensemble_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ensemble TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# Negative and positive controls of the validation report's checks: small ensembles run through
# `rootdem report`. Label `ensemble`, Release build only (far too slow under the sanitizers).
if(NOT ROOTDEM_SANITIZE)
  add_executable(report_control_tests test_report_controls.cpp)
  target_link_libraries(report_control_tests PRIVATE rootdem_test_support GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(report_control_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(report_control_tests rootdem)
  gtest_discover_tests(report_control_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ensemble TIMEOUT 900 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()
