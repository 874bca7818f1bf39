target_sources(ridersim PRIVATE joint_trajectory.cpp motion_profile.cpp motion_loader.cpp)
