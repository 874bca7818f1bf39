target_sources(ridersim PRIVATE scenario_loader.cpp)
