ridersim_add_test(model_test rig_test.cpp rolling_test.cpp closed_loop_test.cpp sensors_test.cpp)
