ridersim_add_test(report_test writers_test.cpp html_report_test.cpp plot_test.cpp)
