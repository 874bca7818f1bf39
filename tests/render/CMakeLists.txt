ridersim_add_test(render_test camera_test.cpp png_io_test.cpp render_test.cpp)
