target_sources(ridersim PRIVATE diagnostics.cpp paths.cpp yaml_reader.cpp)
