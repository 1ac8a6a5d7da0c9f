# The file writer, the directory lock and the program's provenance (common/).
rootdem_gtest_suite(common_tests SOURCE_DIR LIBS rootdem_common
                    SOURCES test_atomic_file.cpp test_dir_lock.cpp test_program_paths.cpp)
