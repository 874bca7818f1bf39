ridersim_library(driver LINKS anthropometry interface
  SOURCES active_balance.cpp ankle_lock.cpp driver_decoration.cpp driver_loads.cpp driver_model.cpp driver_posture.cpp
          dismount_support.cpp joint.cpp joint_angles.cpp passive_joints.cpp postural_adaptation.cpp
          reference_pose.cpp step_off.cpp)
