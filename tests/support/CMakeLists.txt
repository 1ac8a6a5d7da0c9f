# Helpers shared by the tests of every library, in one place: temporary folders and whole-file
# reads (temp_dir), running the built program as a user does (rootdem_command), a process holding a
# lock as a dying run does (lock_holder), small worlds and
# state hashes for the simulator (small_worlds), and header-only snapshot builders for the
# renderer's tests (render_builders.hpp).
add_library(rootdem_test_support STATIC lock_holder.cpp temp_dir.cpp rootdem_command.cpp)
target_link_libraries(rootdem_test_support PUBLIC rootdem_common)
# The program's path is only compiled in; tests that run it add the build dependency themselves.
target_compile_definitions(rootdem_test_support PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>"
                           ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_library(rootdem_test_worlds STATIC small_worlds.cpp)
target_link_libraries(rootdem_test_worlds PUBLIC rootdem_sim rootdem_test_support)
target_compile_definitions(rootdem_test_worlds PRIVATE ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
