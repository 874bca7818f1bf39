ridersim_add_test(render_test camera_test.cpp ground_surface_test.cpp png_io_test.cpp render_test.cpp)

# Speed of a 1280x720 snapshot; run by hand, not by ctest.
add_executable(render_bench EXCLUDE_FROM_ALL render_bench.cpp)
target_link_libraries(render_bench PRIVATE ridersim)
