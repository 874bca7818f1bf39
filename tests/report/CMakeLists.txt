ridersim_add_test(report_test plot_test.cpp)
