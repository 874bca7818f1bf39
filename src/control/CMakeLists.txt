# Controller design: Eigen only (never mixed with `using namespace SimTK`).
target_sources(ridersim PRIVATE planar_model.cpp pole_placement.cpp controller_design.cpp reference_profile.cpp
                               speed_setpoint.cpp)
