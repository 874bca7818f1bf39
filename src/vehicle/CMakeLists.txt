ridersim_library(vehicle LINKS core ground
  SOURCES vehicle_loader.cpp chassis_mass_properties.cpp tire_law.cpp tire_brush.cpp tire_envelope.cpp tire_force.cpp motor_limits.cpp
          motor_torques.cpp vehicle_sensors.cpp vehicle_model.cpp gear_coupling.cpp)
