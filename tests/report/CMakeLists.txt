ridersim_add_test(report_test writers_test.cpp)
