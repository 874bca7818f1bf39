ridersim_add_test(control_test controller_design_test.cpp setpoint_test.cpp balance_law_test.cpp balance_controller_test.cpp
                  safety_detector_test.cpp panic_detectors_test.cpp safety_modes_test.cpp product_law_test.cpp
                  profile_s_curve_test.cpp paced_braking_test.cpp riderless_stop_test.cpp yaw_loop_test.cpp rollover_cap_test.cpp
                  traction_control_test.cpp)
