ridersim_add_test(sim_test scenario_loader_test.cpp scenario_run_test.cpp closed_loop_test.cpp driver_interface_test.cpp
                  scenario_d_pictures_test.cpp speed_test.cpp fault_monitor_test.cpp recorder_test.cpp safety_stop_test.cpp
                  safety_actions_test.cpp step_off_test.cpp disturbance_test.cpp film_test.cpp ground_scenarios_test.cpp
                  friction_test.cpp ground_monitor_test.cpp grade_monitor_test.cpp disturbance_monitor_test.cpp
                  interface_monitor_test.cpp run_results_test.cpp run_monitors_test.cpp brush_tire_test.cpp
                  product_controller_test.cpp grip_scaling_test.cpp homologation_monitor_test.cpp
                  start_clearance_test.cpp opensim_io_test.cpp contact_forces_test.cpp
                  wet_patch_braking_test.cpp yaw_loop_kerb_test.cpp homologation_track_test.cpp)
target_include_directories(sim_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
