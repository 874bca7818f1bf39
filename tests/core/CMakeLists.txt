ridersim_add_test(core_test yaml_reader_test.cpp yaml_bounds_test.cpp named_enum_test.cpp input_file_test.cpp field_reader_test.cpp field_locator_test.cpp
                  field_json_test.cpp field_one_of_test.cpp paths_test.cpp load_cache_test.cpp state_cache_test.cpp)
