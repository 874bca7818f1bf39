add_executable(ridersim_cli main.cpp design_command.cpp run_command.cpp render_command.cpp scale_command.cpp
                            bench_command.cpp sweep_command.cpp keys_command.cpp detectors_command.cpp
                            progress_printer.cpp scenarios_command.cpp new_command.cpp)
set_target_properties(ridersim_cli PROPERTIES OUTPUT_NAME ridersim)
ridersim_include_root(cli_root)
target_include_directories(ridersim_cli PRIVATE "${cli_root}")
target_link_libraries(ridersim_cli PRIVATE ridersim CLI11::CLI11)
target_compile_definitions(ridersim_cli PRIVATE RIDERSIM_VERSION="${PROJECT_VERSION}")
