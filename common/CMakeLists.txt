add_library(rootdem_common STATIC
  atomic_file.cpp
  binary_io.cpp
  dir_lock.cpp
  error.cpp
  plot_runner.cpp
  program_paths.cpp
  spawn_logged.cpp
  write_faults.cpp
)
target_include_directories(rootdem_common PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(rootdem_common PRIVATE
  ROOTDEM_VERSION="${PROJECT_VERSION}" ROOTDEM_GIT_COMMIT="${ROOTDEM_GIT_COMMIT}")
