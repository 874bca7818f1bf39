target_sources(ridersim PRIVATE csv_header.cpp html_report.cpp plot.cpp)
