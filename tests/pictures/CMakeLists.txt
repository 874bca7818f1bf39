ridersim_add_test(pictures_test ground_pictures_test.cpp browser_replay_test.cpp)
target_include_directories(pictures_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
