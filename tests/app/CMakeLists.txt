# Tests of the rootdem program as users run it: commands, exit codes, files, sweeps, resume.
add_executable(app_tests
  app_test_support.cpp
  test_simulate_command.cpp
  test_sweep_command.cpp
  test_study_command.cpp
  test_exit_codes.cpp
)
target_link_libraries(app_tests PRIVATE rootdem_sim pugixml::pugixml nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(ROOTDEM_HAVE_MPI)
  target_compile_definitions(app_tests PRIVATE ROOTDEM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(app_tests rootdem)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# `rootdem analyze`: runs the built program on images the test generates and on bad inputs.
add_executable(rootdem_app_analyze_tests analyze_command_test.cpp)
target_link_libraries(rootdem_app_analyze_tests PRIVATE GTest::gtest_main ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_analyze_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>")
add_dependencies(rootdem_app_analyze_tests rootdem)
gtest_discover_tests(rootdem_app_analyze_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# `rootdem report` and `rootdem compare` on tiny scenes (a few seconds each in Release).
add_executable(rootdem_app_report_tests app_test_support.cpp test_report_command.cpp)
target_link_libraries(rootdem_app_report_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_report_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(rootdem_app_report_tests rootdem)
gtest_discover_tests(rootdem_app_report_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# The studies' building blocks: the blow-up detector and the Pareto-front extraction.
add_executable(study_tests
  study_blowup_test.cpp
  study_flexibility_fit_test.cpp
  study_pareto_test.cpp
)
target_link_libraries(study_tests PRIVATE rootdem_workflow GTest::gtest_main)
gtest_discover_tests(study_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# The report's force-chain data (tip windows of the force view, the cap's chain load).
add_executable(force_figure_tests
  test_force_figures.cpp
  ${CMAKE_SOURCE_DIR}/tests/sim/sim_test_support.cpp
)
target_link_libraries(force_figure_tests PRIVATE rootdem_workflow GTest::gtest_main)
target_compile_definitions(force_figure_tests PRIVATE ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(force_figure_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app TIMEOUT 300)

# The sweep runner's core-sharing decisions (replayed schedules, no processes).
add_executable(sweep_cores_tests test_sweep_cores.cpp)
target_link_libraries(sweep_cores_tests PRIVATE rootdem_workflow GTest::gtest_main)
gtest_discover_tests(sweep_cores_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)
# `rootdem study flexibility --quick` end to end (an ensemble: Release build only, label ensemble).
add_executable(rootdem_app_ensemble_tests app_test_support.cpp test_study_flexibility.cpp)
target_link_libraries(rootdem_app_ensemble_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rootdem_app_ensemble_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(rootdem_app_ensemble_tests rootdem)
gtest_discover_tests(rootdem_app_ensemble_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS ensemble TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# The validation report's statistics and check rules against hand-computed values (no simulation).
add_executable(report_stats_tests
  test_report_stats.cpp
)
target_link_libraries(report_stats_tests PRIVATE rootdem_workflow GTest::gtest_main)
gtest_discover_tests(report_stats_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app)

# Negative and positive controls of the validation report's checks: small ensembles run through
# `rootdem report`. Label `ensemble`, Release build only (far too slow under the sanitizers).
if(NOT ROOTDEM_SANITIZE)
  add_executable(report_control_tests app_test_support.cpp test_report_controls.cpp)
  target_link_libraries(report_control_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(report_control_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>" ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(report_control_tests rootdem)
  gtest_discover_tests(report_control_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ensemble TIMEOUT 900 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endif()

# The photo-pipeline consistency check's negative control: rendered frames, blurred and noisy.
add_executable(report_pipeline_control_tests
  test_report_pipeline_control.cpp
)
target_link_libraries(report_pipeline_control_tests PRIVATE rootdem_workflow GTest::gtest_main)
gtest_discover_tests(report_pipeline_control_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS app TIMEOUT 120)
