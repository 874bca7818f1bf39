ridersim_library(ground LINKS core SOURCES ground_profile.cpp ground_loader.cpp)
