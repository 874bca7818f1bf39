# Model assembly: the vehicle (and a rigid driver) in one MultibodySystem.
ridersim_library(model LINKS control driver motion
  SOURCES rig.cpp integrator_settings.cpp planar_lumping.cpp rigid_driver.cpp prescribed_motion.cpp
          segmented_driver.cpp handlebar_stem.cpp external_forces.cpp disturbance_schedule.cpp payload.cpp
          disturbances.cpp body_names.cpp)
