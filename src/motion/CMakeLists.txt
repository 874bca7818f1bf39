ridersim_library(motion LINKS core SOURCES joint_trajectory.cpp motion_profile.cpp motion_loader.cpp opensim_table.cpp
                 table_motion.cpp lowpass_filter.cpp)
