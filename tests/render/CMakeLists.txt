# tests for render: geometry, colours and pixel layout without GL; masks, photos, files and the
# `rootdem render` / `rootdem bench-render` commands through OSMesa (no display needed). The movie
# has its own executable so the others do not load OpenCV's video I/O at start-up.
rootdem_gtest_suite(render_tests SOURCE_DIR LABELS render TIMEOUT 120
                    LIBS rootdem_render rootdem_test_support nlohmann_json::nlohmann_json SOURCES
  test_frame_files.cpp
  test_force_view.cpp
  test_frame_renderer.cpp
  test_image_geometry.cpp
  test_mask_geometry.cpp
  test_photo_palette.cpp
  test_pixel_layout.cpp
  test_render_command.cpp
  test_snapshot_roundtrip.cpp
  ${CMAKE_SOURCE_DIR}/tests/formats/snapshot_equality.cpp
)
# The command tests run the real program.
add_dependencies(render_tests rootdem)
target_compile_definitions(render_tests PRIVATE ROOTDEM_EXE="$<TARGET_FILE:rootdem>")

rootdem_gtest_suite(render_movie_tests LABELS render TIMEOUT 120 LIBS rootdem_render_movie rootdem_test_support
                    SOURCES test_movie.cpp)
