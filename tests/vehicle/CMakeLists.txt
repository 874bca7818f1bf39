ridersim_add_test(vehicle_test vehicle_loader_test.cpp chassis_mass_properties_test.cpp tire_law_test.cpp tire_envelope_test.cpp
                  tire_force_test.cpp tire_ground_features_test.cpp tire_brush_test.cpp
                  motor_limits_test.cpp
                  wheel_decoration_test.cpp)
