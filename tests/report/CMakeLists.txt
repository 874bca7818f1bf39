ridersim_add_test(report_test html_report_test.cpp plot_test.cpp)
