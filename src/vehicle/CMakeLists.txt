target_sources(ridersim PRIVATE vehicle_loader.cpp)
