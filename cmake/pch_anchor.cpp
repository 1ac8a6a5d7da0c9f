// Holds the test suite's precompiled header (cmake/precompiled_headers.cmake); compiles to nothing.
