target_sources(ridersim PRIVATE csv_header.cpp plot.cpp)
